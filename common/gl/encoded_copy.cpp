#include "common/gl/encoded_copy.hpp"

namespace water {

EncodedCopy::EncodedCopy(ShaderLibrary& shaders)
    : copy_(&shaders.load("common/fullscreen.vert", "common/encoded_copy.frag")) {}

void EncodedCopy::draw(const Texture& picture, GLuint target, int width, int height) const {
    glBindFramebuffer(GL_FRAMEBUFFER, target);
    glViewport(0, 0, width, height);
    const GLboolean depthTest = glIsEnabled(GL_DEPTH_TEST);
    const GLboolean blend = glIsEnabled(GL_BLEND);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_BLEND);
    copy_->use();
    copy_->setTexture("picture", picture, 0);
    triangle_.draw();
    if (depthTest == GL_TRUE) {
        glEnable(GL_DEPTH_TEST);
    }
    if (blend == GL_TRUE) {
        glEnable(GL_BLEND);
    }
}

}  // namespace water
