#include "common/app/window_keys.hpp"

#include <GLFW/glfw3.h>

namespace water {

void WindowKeys::handle(GLFWwindow* window, bool uiHasKeyboard, bool& showUi, Camera& camera,
                        FrameClock& clock) {
    if (pressed(window, 0, GLFW_KEY_F1)) {
        showUi = !showUi;
    }
    const bool tab = pressed(window, 1, GLFW_KEY_TAB);
    const bool pause = pressed(window, 2, GLFW_KEY_P);
    const bool step = pressed(window, 3, GLFW_KEY_N);
    if (uiHasKeyboard) {  // typing into the panel
        return;
    }
    if (tab) {
        camera.mode = camera.mode == Camera::Mode::Orbit ? Camera::Mode::Fly : Camera::Mode::Orbit;
    }
    if (pause) {
        clock.togglePause();
    }
    if (step) {
        clock.step();
    }
}

bool WindowKeys::pressed(GLFWwindow* window, int slot, int key) {
    const bool down = glfwGetKey(window, key) == GLFW_PRESS;
    const bool press = down && !wasDown_[slot];
    wasDown_[slot] = down;
    return press;
}

}  // namespace water
