#include "chapters/08_caustics/shadow_map.hpp"

#include <stdexcept>
#include <string>

namespace water {

ShadowMap::ShadowMap(int size) : size_(size), depth_(GL_TEXTURE_2D) {
    glBindTexture(GL_TEXTURE_2D, depth_.id());
    glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT24, size, size, 0, GL_DEPTH_COMPONENT,
                 GL_UNSIGNED_INT, nullptr);
    depth_.setSampling(GL_LINEAR, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
    GLuint fbo = 0;
    glGenFramebuffers(1, &fbo);
    fbo_ = GlHandle<detail::deleteFramebuffer>(fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, depth_.id(), 0);
    const GLenum noColour = GL_NONE;  // glDrawBuffers: OpenGL ES (WebGL2) has no glDrawBuffer
    glDrawBuffers(1, &noColour);
    glReadBuffer(GL_NONE);
    const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    if (status != GL_FRAMEBUFFER_COMPLETE) {
        throw std::runtime_error("shadow map " + std::to_string(size) +
                                 "^2 is incomplete (status " + std::to_string(status) + ")");
    }
}

void ShadowMap::bind() const {
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_.id());
    glViewport(0, 0, size_, size_);
    glClear(GL_DEPTH_BUFFER_BIT);
}

}  // namespace water
