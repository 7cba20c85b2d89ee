#include "common/app/window.hpp"

#include "common/gl/gl.hpp"

#include <GLFW/glfw3.h>

#include <chrono>
#include <cstdlib>
#include <stdexcept>
#include <thread>

namespace water {
namespace {

// GLFW reports errors through a callback; the last one is kept to explain a failure.
std::string& lastGlfwError() {
    thread_local std::string error;
    return error;
}

void onGlfwError(int code, const char* description) {
    lastGlfwError() = std::string(description) + " (GLFW error " + std::to_string(code) + ")";
}

#ifndef __EMSCRIPTEN__
// What the system offers when a 3.3 core context cannot be had: a context with no version
// requested, asked for its version string.
std::string offeredVersion() {
    glfwDefaultWindowHints();
    glfwWindowHint(GLFW_VISIBLE, GLFW_FALSE);
    GLFWwindow* probe = glfwCreateWindow(16, 16, "probe", nullptr, nullptr);
    if (probe == nullptr) {
        return "no OpenGL context at all (" + lastGlfwError() + ")";
    }
    glfwMakeContextCurrent(probe);
    std::string offered = "unknown";
    if (gladLoadGL(glfwGetProcAddress) != 0) {
        offered = glVersionLine();
    }
    glfwMakeContextCurrent(nullptr);
    glfwDestroyWindow(probe);
    return offered;
}
#endif

}  // namespace

std::string glVersionLine() {
    const auto* version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
    const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    return std::string("OpenGL ") + (version ? version : "?") + " (" + (renderer ? renderer : "?") +
           ")";
}

Window::Window(int width, int height, const std::string& title, bool visible) {
    glfwSetErrorCallback(onGlfwError);
    // A display server under load (e.g. Xvfb with tests starting in parallel) can refuse a
    // connection for a moment: try a few times before giving up.
    bool initialised = glfwInit() == GLFW_TRUE;
    const bool haveDisplay =
        std::getenv("DISPLAY") != nullptr || std::getenv("WAYLAND_DISPLAY") != nullptr;
    for (int attempt = 0; !initialised && haveDisplay && attempt < 5; ++attempt) {
        std::this_thread::sleep_for(std::chrono::milliseconds(100 << attempt));
        initialised = glfwInit() == GLFW_TRUE;
    }
    if (!initialised) {
        throw std::runtime_error("cannot open a window: " + lastGlfwError() +
                                 ". Without a display, run under xvfb-run -a");
    }
#ifdef __EMSCRIPTEN__
    // The canvas's WebGL2 context: its functions are linked in, nothing to load. The browser
    // paces the frames (common/app/session.cpp), so there is no swap interval to set.
    (void)visible;
    window_ = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
    if (window_ == nullptr) {
        glfwTerminate();
        throw std::runtime_error("WebGL2 is required, but this browser gives no WebGL2 context (" +
                                 lastGlfwError() + ")");
    }
    glfwMakeContextCurrent(window_);
#else
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    glfwWindowHint(GLFW_OPENGL_DEBUG_CONTEXT, GLFW_TRUE);
    glfwWindowHint(GLFW_VISIBLE, visible ? GLFW_TRUE : GLFW_FALSE);
    glfwWindowHint(GLFW_SCALE_TO_MONITOR, GLFW_TRUE);
    window_ = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
    if (window_ == nullptr) {
        const std::string offered = offeredVersion();
        glfwTerminate();
        throw std::runtime_error("OpenGL 3.3 core profile is required, but this system offers " +
                                 offered);
    }
    glfwMakeContextCurrent(window_);
    const int version = gladLoadGL(glfwGetProcAddress);
    if (version == 0 || GLAD_VERSION_MAJOR(version) * 10 + GLAD_VERSION_MINOR(version) < 33) {
        const std::string offered = version == 0 ? "no loadable OpenGL" : glVersionLine();
        glfwDestroyWindow(window_);
        glfwTerminate();
        throw std::runtime_error("OpenGL 3.3 core profile is required, but this system offers " +
                                 offered);
    }
    glfwSwapInterval(visible ? 1 : 0);
#endif
}

Window::~Window() {
    glfwDestroyWindow(window_);
    glfwTerminate();
}

bool Window::shouldClose() const {
    return glfwWindowShouldClose(window_) == GLFW_TRUE;
}

void Window::framebufferSize(int& width, int& height) const {
    glfwGetFramebufferSize(window_, &width, &height);
}

void Window::swapBuffers() const {
    glfwSwapBuffers(window_);
}

}  // namespace water
