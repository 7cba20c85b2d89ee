#include "common/gl/frame.hpp"

namespace water {

void Frame::bindTarget() const {
    glBindFramebuffer(GL_FRAMEBUFFER, target);
    glViewport(0, 0, width, height);
}

void drawSideBySide(const Frame& frame, Framebuffer& leftTarget,
                    const std::function<void(const Frame&)>& drawLeft,
                    const std::function<void(const Frame&)>& drawRight) {
    leftTarget.setFormat(kFrameColorFormat);
    leftTarget.resize(frame.width, frame.height);
    Frame left = frame;
    left.target = leftTarget.id();
    left.bindTarget();
    drawLeft(left);
    frame.bindTarget();
    drawRight(frame);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, leftTarget.id());
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, frame.target);
    glBlitFramebuffer(0, 0, frame.width / 2, frame.height, 0, 0, frame.width / 2, frame.height,
                      GL_COLOR_BUFFER_BIT, GL_NEAREST);
    frame.bindTarget();
}

}  // namespace water
