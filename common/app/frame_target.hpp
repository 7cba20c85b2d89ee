// Where the run loop draws a frame, and how it reaches the PNG and the screen.
//
// Light is computed linear and encoded once, as it is written: the target is GL_SRGB8_ALPHA8
// and GL_FRAMEBUFFER_SRGB is on while the chapter draws, so each pixel is encoded as it is
// stored, with no pass of its own. Then, with `antialias` on, its edges are smoothed
// (common/gl/edge_smoothing.hpp). The labels and the panel come last, with the encoding off:
// ImGui draws display colours. The page that says why: docs/01_ads_lighting.md. (In the
// browser an sRGB target always encodes: common/gl/encoded_copy.hpp says what changes.)
#pragma once

#include "common/core/params.hpp"
#include "common/gl/edge_smoothing.hpp"
#ifdef __EMSCRIPTEN__
#include "common/gl/encoded_copy.hpp"
#endif
#include "common/gl/frame.hpp"
#include "common/gl/gl_objects.hpp"
#include "common/gl/gpu_timer.hpp"
#include "common/gl/shader.hpp"

namespace water {

// The run loop's own parameter of every chapter: `antialias` (on by default).
struct FrameSettings {
    bool antialias = true;
    void declare(Params& params);
};

class FrameTarget {
  public:
    FrameTarget(const FrameSettings& settings, ShaderLibrary& shaders);

    // Makes the target of the frame's size, and points frame.target at it.
    void prepare(Frame& frame);
    // From here on what is drawn is linear light, encoded as it is stored.
    void beginLinear() const;
    // The encoding off, and the edges of `picture` (the frame's target, or compare mode's
    // other half) smoothed, as the pass "antialias".
    void finishPicture(const Framebuffer& picture, GpuTimer& timer);
    // The frame's target: what the panel is drawn over and the screenshot reads.
    const Framebuffer& shown() const { return shown_; }
    // Copies the shown picture to the window, byte for byte.
    void present() const;

  private:
    const FrameSettings& settings_;
    Framebuffer shown_;
    EdgeSmoothing smoothing_;
#ifdef __EMSCRIPTEN__
    EncodedCopy toCanvas_;  // present(): WebGL2's blit into the canvas would decode
#endif
};

}  // namespace water
