// A GLFW window with an OpenGL 3.3 core context (forward compatible, so macOS works); in the
// browser, the page's canvas with a WebGL2 context.
#pragma once

#include <string>

struct GLFWwindow;

namespace water {

class Window {
  public:
    // Throws std::runtime_error with one clear line: no display, or no 3.3 core context
    // (naming what the system offered).
    Window(int width, int height, const std::string& title, bool visible);
    ~Window();
    Window(const Window&) = delete;
    Window& operator=(const Window&) = delete;

    GLFWwindow* handle() const { return window_; }
    bool shouldClose() const;
    void framebufferSize(int& width, int& height) const;
    void swapBuffers() const;

  private:
    GLFWwindow* window_ = nullptr;
};

// The "OpenGL x.y (renderer)" line of the current context.
std::string glVersionLine();

}  // namespace water
