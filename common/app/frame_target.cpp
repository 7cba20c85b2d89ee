#include "common/app/frame_target.hpp"

namespace water {

void FrameSettings::declare(Params& params) {
    params
        .addBool("antialias", &antialias, true,
                 "smooth the edges' steps after the frame is drawn (FXAA-like)")
        .uniform = false;
}

FrameTarget::FrameTarget(const FrameSettings& settings, ShaderLibrary& shaders)
    : settings_(settings),
      shown_(kFrameColorFormat),
      smoothing_(shaders)
#ifdef __EMSCRIPTEN__
      ,
      toCanvas_(shaders)
#endif
{
}

void FrameTarget::prepare(Frame& frame) {
    shown_.resize(frame.width, frame.height);
    frame.target = shown_.id();
}

// In the browser there is no switch: an sRGB target always encodes (common/gl/encoded_copy.hpp).
void FrameTarget::beginLinear() const {
#ifndef __EMSCRIPTEN__
    glEnable(GL_FRAMEBUFFER_SRGB);
#endif
}

void FrameTarget::finishPicture(const Framebuffer& picture, GpuTimer& timer) {
#ifndef __EMSCRIPTEN__
    glDisable(GL_FRAMEBUFFER_SRGB);
#endif
    if (settings_.antialias) {
        auto pass = timer.pass("antialias");
        smoothing_.apply(picture);
    }
}

void FrameTarget::present() const {
#ifdef __EMSCRIPTEN__
    // A blit would decode them: a draw copies the bytes.
    toCanvas_.draw(shown_.color(), 0, shown_.width(), shown_.height());
#else
    // The encoding is off: the bytes are copied as they are, already encoded.
    glBindFramebuffer(GL_READ_FRAMEBUFFER, shown_.id());
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
    glBlitFramebuffer(0, 0, shown_.width(), shown_.height(), 0, 0, shown_.width(), shown_.height(),
                      GL_COLOR_BUFFER_BIT, GL_NEAREST);
#endif
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

}  // namespace water
