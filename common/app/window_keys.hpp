// Keys that belong to the run loop rather than the camera: F1 (panel), Tab (orbit / fly),
// P (pause the animation clock), N (one 1/60 s step while paused). Each acts on the press.
#pragma once

#include "common/core/camera.hpp"
#include "common/core/frame_clock.hpp"

struct GLFWwindow;

namespace water {

class WindowKeys {
  public:
    void handle(GLFWwindow* window, bool uiHasKeyboard, bool& showUi, Camera& camera,
                FrameClock& clock);

  private:
    bool pressed(GLFWwindow* window, int slot, int key);
    bool wasDown_[4] = {false, false, false, false};
};

}  // namespace water
