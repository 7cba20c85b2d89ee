// What a frame is: its clock, its camera and the surface it draws to. Below the run loop, so
// that scene code can take a Frame (and time its passes with a GpuTimer) without including it.
#pragma once

#include "common/core/camera.hpp"
#include "common/gl/gl_objects.hpp"
#include "common/gl/gpu_timer.hpp"

#include <glm/mat4x4.hpp>

#include <functional>

namespace water {

// How every frame's target stores its pixels (common/app/frame_target.hpp): linear light,
// written sRGB-encoded (GL_FRAMEBUFFER_SRGB is on while a chapter draws). A copy of the frame
// (drawSideBySide, compare mode) is made the same way.
inline constexpr GLenum kFrameColorFormat = GL_SRGB8_ALPHA8;

struct Frame {
    double time = 0.0;       // seconds; fixed by --time, else advancing
    double deltaTime = 0.0;  // seconds since the previous frame
    long index = 0;          // 0 for the first frame
    int width = 1;           // the target's size in pixels (framebuffer pixels, HiDPI aware)
    int height = 1;
    GLuint target = 0;  // the framebuffer to draw the final image into (kFrameColorFormat)
    const Camera* camera = nullptr;
    glm::mat4 view{1.0f};
    glm::mat4 projection{1.0f};

    float aspect() const { return static_cast<float>(width) / static_cast<float>(height); }
    // Binds the frame's target and sets the viewport to it (after offscreen passes).
    void bindTarget() const;
};

// The same frame drawn twice, side by side: `drawLeft` into `leftTarget` (given the frame's size
// and kFrameColorFormat), `drawRight` into the frame's target, then the left half of the first
// copied over the second. Leaves the frame's target bound. (Compare mode's split,
// common/core/split_view.hpp, is the run loop's own; this is for a chapter's comparison of two of
// its models.)
void drawSideBySide(const Frame& frame, Framebuffer& leftTarget,
                    const std::function<void(const Frame&)>& drawLeft,
                    const std::function<void(const Frame&)>& drawRight);

}  // namespace water
