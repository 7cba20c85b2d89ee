#include "common/app/frame_target.hpp"

namespace water {

FrameTarget::FrameTarget() : shown_(kFrameColorFormat) {}

void FrameTarget::prepare(Frame& frame) {
    shown_.resize(frame.width, frame.height);
    frame.target = shown_.id();
}

void FrameTarget::beginLinear() const {
    glEnable(GL_FRAMEBUFFER_SRGB);
}

void FrameTarget::finishPicture(const Framebuffer& /*picture*/, GpuTimer& /*timer*/) {
    glDisable(GL_FRAMEBUFFER_SRGB);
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
