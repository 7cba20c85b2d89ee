#include "common/app/camera_input.hpp"

#include <GLFW/glfw3.h>

#include <glm/vec3.hpp>

namespace water {

void CameraInput::attach(GLFWwindow* window) {
    glfwSetWindowUserPointer(window, this);
    glfwSetScrollCallback(window, onScroll);
    glfwGetCursorPos(window, &lastMouse_.x, &lastMouse_.y);
}

void CameraInput::onScroll(GLFWwindow* window, double /*dx*/, double dy) {
    static_cast<CameraInput*>(glfwGetWindowUserPointer(window))->scroll_ += dy;
}

void CameraInput::drive(GLFWwindow* window, Camera& camera, double dt, bool uiHasMouse,
                        bool uiHasKeyboard) {
    glm::dvec2 mouse;
    glfwGetCursorPos(window, &mouse.x, &mouse.y);
    const glm::dvec2 delta = mouse - lastMouse_;
    lastMouse_ = mouse;
    if (!uiHasMouse) {
        if (glfwGetMouseButton(window, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS) {
            const float sign = camera.mode == Camera::Mode::Orbit ? 1.0f : -1.0f;
            camera.rotate(sign * static_cast<float>(delta.x) * 0.25f,
                          -sign * static_cast<float>(delta.y) * 0.25f);
        }
        camera.zoom(static_cast<float>(scroll_) * 0.1f);
    }
    scroll_ = 0.0;
    if (uiHasKeyboard) {
        return;
    }
    auto down = [&](int key) { return glfwGetKey(window, key) == GLFW_PRESS ? 1.0f : 0.0f; };
    const float speed = static_cast<float>(dt) * 3.0f * (1.0f + 3.0f * down(GLFW_KEY_LEFT_SHIFT));
    camera.move(glm::vec3(down(GLFW_KEY_D) - down(GLFW_KEY_A), down(GLFW_KEY_E) - down(GLFW_KEY_Q),
                          down(GLFW_KEY_W) - down(GLFW_KEY_S)) *
                speed);
    camera.roll((down(GLFW_KEY_C) - down(GLFW_KEY_Z)) * static_cast<float>(dt) * 45.0f);
}

}  // namespace water
