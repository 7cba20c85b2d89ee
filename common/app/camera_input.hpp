// The mouse and the keys that drive the camera: orbit (left drag), zoom (wheel), move (WASD,
// Q/E down/up), roll (Z/C), Shift: faster. Tab (orbit / fly) is one of the window keys.
#pragma once

#include "common/core/camera.hpp"

#include <glm/vec2.hpp>

struct GLFWwindow;

namespace water {

class CameraInput {
  public:
    // Receives the window's scroll wheel (through its user pointer). The input must stay where
    // it is while the window lives.
    void attach(GLFWwindow* window);
    // Moves the camera by what the mouse and the keys did since the last call. The panel keeps
    // the mouse or the keyboard while it has them.
    void drive(GLFWwindow* window, Camera& camera, double dt, bool uiHasMouse, bool uiHasKeyboard);

  private:
    static void onScroll(GLFWwindow* window, double dx, double dy);
    double scroll_ = 0.0;
    glm::dvec2 lastMouse_{0.0};
};

}  // namespace water
