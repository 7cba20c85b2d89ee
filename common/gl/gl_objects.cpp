#include "common/gl/gl_objects.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace water {
namespace detail {
void deleteBuffer(GLuint id) {
    glDeleteBuffers(1, &id);
}
void deleteVertexArray(GLuint id) {
    glDeleteVertexArrays(1, &id);
}
void deleteTexture(GLuint id) {
    glDeleteTextures(1, &id);
}
void deleteFramebuffer(GLuint id) {
    glDeleteFramebuffers(1, &id);
}
void deleteRenderbuffer(GLuint id) {
    glDeleteRenderbuffers(1, &id);
}
void deleteProgram(GLuint id) {
    glDeleteProgram(id);
}
void deleteShader(GLuint id) {
    glDeleteShader(id);
}
void deleteQuery(GLuint id) {
    glDeleteQueries(1, &id);
}
}  // namespace detail

Buffer makeBuffer() {
    GLuint id = 0;
    glGenBuffers(1, &id);
    return Buffer(id);
}

VertexArray makeVertexArray() {
    GLuint id = 0;
    glGenVertexArrays(1, &id);
    return VertexArray(id);
}

Query makeQuery() {
    GLuint id = 0;
    glGenQueries(1, &id);
    return Query(id);
}

Texture::Texture(GLenum target) : target_(target) {
    GLuint id = 0;
    glGenTextures(1, &id);
    handle_ = GlHandle<detail::deleteTexture>(id);
}

void Texture::bind(int unit) const {
    glActiveTexture(GL_TEXTURE0 + static_cast<GLenum>(unit));
    glBindTexture(target_, id());
}

void Texture::setSampling(GLenum filter, GLenum wrap) const {
    glBindTexture(target_, id());
    const GLint minFilter = static_cast<GLint>(filter);
    glTexParameteri(target_, GL_TEXTURE_MIN_FILTER, minFilter);
    // Magnification has no mipmaps: it takes the nearest or linear part of the filter.
    const bool nearest = filter == GL_NEAREST || filter == GL_NEAREST_MIPMAP_NEAREST ||
                         filter == GL_NEAREST_MIPMAP_LINEAR;
    glTexParameteri(target_, GL_TEXTURE_MAG_FILTER, nearest ? GL_NEAREST : GL_LINEAR);
    glTexParameteri(target_, GL_TEXTURE_WRAP_S, static_cast<GLint>(wrap));
    glTexParameteri(target_, GL_TEXTURE_WRAP_T, static_cast<GLint>(wrap));
    if (target_ == GL_TEXTURE_3D || target_ == GL_TEXTURE_CUBE_MAP) {
        glTexParameteri(target_, GL_TEXTURE_WRAP_R, static_cast<GLint>(wrap));
    }
}

Texture makeTexture2D(int width, int height, int channels, const void* pixels, GLenum type) {
    GLenum format = GL_RGBA;
    GLenum internal = type == GL_FLOAT ? GL_RGBA32F : GL_RGBA8;
    if (channels == 1) {
        format = GL_RED;
        internal = type == GL_FLOAT ? GL_R32F : GL_R8;
    } else if (channels == 3) {
        format = GL_RGB;
        internal = type == GL_FLOAT ? GL_RGB32F : GL_RGB8;
    }
    Texture texture(GL_TEXTURE_2D);
    glBindTexture(GL_TEXTURE_2D, texture.id());
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, static_cast<GLint>(internal), width, height, 0, format, type,
                 pixels);
    texture.setSampling(GL_LINEAR, GL_REPEAT);
    return texture;
}

Texture makeMipmappedTexture(const Image& image, ColorSpace space) {
    if (image.channels != 4) {
        throw std::invalid_argument("makeMipmappedTexture: needs 4 channels, got " +
                                    std::to_string(image.channels));
    }
    Texture texture(GL_TEXTURE_2D);
    glBindTexture(GL_TEXTURE_2D, texture.id());
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    const GLint internal = space == ColorSpace::Srgb ? GL_SRGB8_ALPHA8 : GL_RGBA8;
    Image level = image;
    for (GLint index = 0;; ++index) {
        glTexImage2D(GL_TEXTURE_2D, index, internal, level.width, level.height, 0, GL_RGBA,
                     GL_UNSIGNED_BYTE, level.pixels.data());
        if (level.width == 1 && level.height == 1) {
            break;
        }
        level = halveImage(level, space);
    }
    // Bilinear within the nearest mip level: blending two levels (trilinear) costs a second
    // set of fetches for a difference hard to see (docs/performance.md).
    texture.setSampling(GL_LINEAR_MIPMAP_NEAREST, GL_REPEAT);
    return texture;
}

Framebuffer::Framebuffer(GLenum colorFormat, Depth depth)
    : colorFormat_(colorFormat), depthKind_(depth) {
    GLuint id = 0;
    glGenFramebuffers(1, &id);
    fbo_ = GlHandle<detail::deleteFramebuffer>(id);
}

void Framebuffer::resize(int width, int height, float scale) {
    width = std::max(static_cast<int>(static_cast<float>(width) * scale), 1);
    height = std::max(static_cast<int>(static_cast<float>(height) * scale), 1);
    if (width == width_ && height == height_) {
        return;
    }
    width_ = width;
    height_ = height;

    color_ = Texture(GL_TEXTURE_2D);
    glBindTexture(GL_TEXTURE_2D, color_.id());
    const bool isFloat = colorFormat_ == GL_RGBA16F || colorFormat_ == GL_RGBA32F ||
                         colorFormat_ == GL_R16F || colorFormat_ == GL_R32F ||
                         colorFormat_ == GL_RG32F;
    // No pixels are given, but OpenGL ES (WebGL2) still wants the channels the format has.
    const GLenum channels = colorFormat_ == GL_R16F || colorFormat_ == GL_R32F ? GL_RED
                            : colorFormat_ == GL_RG32F                         ? GL_RG
                                                                               : GL_RGBA;
    glTexImage2D(GL_TEXTURE_2D, 0, static_cast<GLint>(colorFormat_), width, height, 0, channels,
                 isFloat ? GL_FLOAT : GL_UNSIGNED_BYTE, nullptr);
    color_.setSampling(GL_LINEAR, GL_CLAMP_TO_EDGE);

    glBindFramebuffer(GL_FRAMEBUFFER, fbo_.id());
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, color_.id(), 0);
    if (depthKind_ == Depth::Texture) {
        depthTexture_ = Texture(GL_TEXTURE_2D);
        glBindTexture(GL_TEXTURE_2D, depthTexture_.id());
        glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH24_STENCIL8, width, height, 0, GL_DEPTH_STENCIL,
                     GL_UNSIGNED_INT_24_8, nullptr);
        depthTexture_.setSampling(GL_NEAREST, GL_CLAMP_TO_EDGE);
        glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_TEXTURE_2D,
                               depthTexture_.id(), 0);
    } else {
        GLuint rb = 0;
        glGenRenderbuffers(1, &rb);
        depth_ = Renderbuffer(rb);
        glBindRenderbuffer(GL_RENDERBUFFER, rb);
        glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH24_STENCIL8, width, height);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, rb);
    }
    const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE) {
        // OpenGL ES 3.0 (WebGL2) draws into float targets only with EXT_color_buffer_float
        // (and blends them with EXT_float_blend): the usual reason there.
        const std::string floats =
            isFloat ? ": drawing into a float target needs EXT_color_buffer_float, which a "
                      "browser's WebGL2 may lack (try another browser, or one with a GPU)"
                    : "";
        throw std::runtime_error("framebuffer " + std::to_string(width) + "x" +
                                 std::to_string(height) + " is incomplete (status " +
                                 std::to_string(status) + ")" + floats);
    }
}

void Framebuffer::setFormat(GLenum colorFormat) {
    if (colorFormat == colorFormat_) {
        return;
    }
    colorFormat_ = colorFormat;
    width_ = 0;  // the next resize() makes the attachments
    height_ = 0;
}

void Framebuffer::bind() const {
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_.id());
    glViewport(0, 0, width_, height_);
}

void copyColorBytes(const Framebuffer& from, const Framebuffer& to, ByteCopy how) {
#ifdef __EMSCRIPTEN__
    // WebGL2 has neither glCopyImageSubData nor a switch for the encoding, and a blit between
    // an sRGB and a linear target converts: only a blit between alike targets copies bytes.
    (void)how;
    if ((from.colorFormat() == GL_SRGB8_ALPHA8) != (to.colorFormat() == GL_SRGB8_ALPHA8)) {
        throw std::logic_error(
            "copyColorBytes: in WebGL2 a blit between an sRGB and a linear target converts "
            "(copy with common/gl/encoded_copy.hpp)");
    }
#else
    if (how == ByteCopy::Fastest && GLAD_GL_ARB_copy_image != 0) {
        glCopyImageSubData(from.color().id(), GL_TEXTURE_2D, 0, 0, 0, 0, to.color().id(),
                           GL_TEXTURE_2D, 0, 0, 0, 0, from.width(), from.height(), 1);
        return;
    }
    const GLboolean encoding = glIsEnabled(GL_FRAMEBUFFER_SRGB);
    glDisable(GL_FRAMEBUFFER_SRGB);
#endif
    glBindFramebuffer(GL_READ_FRAMEBUFFER, from.id());
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, to.id());
    glBlitFramebuffer(0, 0, from.width(), from.height(), 0, 0, from.width(), from.height(),
                      GL_COLOR_BUFFER_BIT, GL_NEAREST);
#ifndef __EMSCRIPTEN__
    if (encoding == GL_TRUE) {
        glEnable(GL_FRAMEBUFFER_SRGB);
    }
#endif
}

}  // namespace water
