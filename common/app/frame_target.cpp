#include "common/app/frame_target.hpp"

namespace water {

void FrameSettings::declare(Params& params) {
    params
        .addBool("antialias", &antialias, true,
                 "smooth the edges' steps after the frame is drawn (FXAA-like)")
        .uniform = false;
}

FrameTarget::FrameTarget(const FrameSettings& settings, ShaderLibrary& shaders)
    : settings_(settings), shown_(kFrameColorFormat), smoothing_(shaders) {}

void FrameTarget::prepare(Frame& frame) {
    shown_.resize(frame.width, frame.height);
    frame.target = shown_.id();
}

void FrameTarget::beginLinear() const {
    glEnable(GL_FRAMEBUFFER_SRGB);
}

void FrameTarget::finishPicture(const Framebuffer& picture, GpuTimer& timer) {
    glDisable(GL_FRAMEBUFFER_SRGB);
    if (settings_.antialias) {
        auto pass = timer.pass("antialias");
        smoothing_.apply(picture);
    }
}

void FrameTarget::present() const {
    // The encoding is off: the bytes are copied as they are, already encoded.
    glBindFramebuffer(GL_READ_FRAMEBUFFER, shown_.id());
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
    glBlitFramebuffer(0, 0, shown_.width(), shown_.height(), 0, 0, shown_.width(), shown_.height(),
                      GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

}  // namespace water
