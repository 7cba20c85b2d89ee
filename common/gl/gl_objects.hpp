// Small move-only owners of OpenGL objects: each deletes its object when it goes away, so
// no chapter calls glDelete*. They need a current GL context.
#pragma once

#include "common/core/image.hpp"
#include "common/gl/gl.hpp"

#include <utility>

namespace water {

// Owns one GL name; `Deleter` frees it. Move-only.
template <void (*Deleter)(GLuint)>
class GlHandle {
  public:
    GlHandle() = default;
    explicit GlHandle(GLuint id) : id_(id) {}
    ~GlHandle() { reset(); }
    GlHandle(const GlHandle&) = delete;
    GlHandle& operator=(const GlHandle&) = delete;
    GlHandle(GlHandle&& other) noexcept : id_(std::exchange(other.id_, 0)) {}
    GlHandle& operator=(GlHandle&& other) noexcept {
        if (this != &other) {
            reset();
            id_ = std::exchange(other.id_, 0);
        }
        return *this;
    }
    GLuint id() const { return id_; }
    explicit operator bool() const { return id_ != 0; }
    void reset() {
        if (id_ != 0) {
            Deleter(id_);
            id_ = 0;
        }
    }

  private:
    GLuint id_ = 0;
};

namespace detail {
void deleteBuffer(GLuint id);
void deleteVertexArray(GLuint id);
void deleteTexture(GLuint id);
void deleteFramebuffer(GLuint id);
void deleteRenderbuffer(GLuint id);
void deleteProgram(GLuint id);
void deleteShader(GLuint id);
void deleteQuery(GLuint id);
}  // namespace detail

using Buffer = GlHandle<detail::deleteBuffer>;
using VertexArray = GlHandle<detail::deleteVertexArray>;
using Renderbuffer = GlHandle<detail::deleteRenderbuffer>;
using ShaderObject = GlHandle<detail::deleteShader>;
using ProgramObject = GlHandle<detail::deleteProgram>;
using Query = GlHandle<detail::deleteQuery>;

Buffer makeBuffer();
VertexArray makeVertexArray();
Query makeQuery();

// A texture of one target (2D, 3D or cube map).
class Texture {
  public:
    Texture() = default;
    explicit Texture(GLenum target);
    GLenum target() const { return target_; }
    GLuint id() const { return handle_.id(); }
    explicit operator bool() const { return static_cast<bool>(handle_); }
    void bind(int unit) const;
    // Sets min/mag filter and the wrap mode on every axis.
    void setSampling(GLenum filter, GLenum wrap) const;

  private:
    GlHandle<detail::deleteTexture> handle_;
    GLenum target_ = GL_TEXTURE_2D;
};

// A 2D texture filled from tightly packed pixels (channels 1, 3 or 4; 8 bits or float).
Texture makeTexture2D(int width, int height, int channels, const void* pixels, GLenum type);

// An RGBA8 texture with its whole mip chain, each level made on the CPU by halveImage (so
// `image` must have power-of-two sides and 4 channels): the same work glGenerateMipmap does,
// done where its cost is known (docs/performance.md says what it saves at start-up).
// ColorSpace::Srgb stores display colours as GL_SRGB8_ALPHA8: sampling decodes them to linear
// light, and each level is the mean of the light above it.
Texture makeMipmappedTexture(const Image& image, ColorSpace space);

// An offscreen render target: a colour texture plus depth, resized to follow the window.
class Framebuffer {
  public:
    enum class Depth { Hidden, Texture };  // a renderbuffer, or a texture shaders can read
    // colorFormat: GL_RGBA8, GL_SRGB8_ALPHA8 (linear light stored encoded: written with
    // GL_FRAMEBUFFER_SRGB on, decoded when sampled), GL_RGBA16F, ... Depth::Texture keeps the
    // depth in a texture that shaders can read (depthTexture()), e.g. to tell what lies in front;
    // Depth::Hidden is a renderbuffer with a stencil (GL_DEPTH24_STENCIL8).
    explicit Framebuffer(GLenum colorFormat = GL_RGBA8, Depth depth = Depth::Hidden);
    // Reallocates the attachments when the size changes; cheap when it does not.
    // `scale` < 1 gives a lower resolution than the window (at least 1x1).
    void resize(int width, int height, float scale = 1.0f);
    // Another colour format: the attachments are made again at the next resize().
    void setFormat(GLenum colorFormat);
    void bind() const;  // binds it and sets the viewport to its size
    GLuint id() const { return fbo_.id(); }
    GLenum colorFormat() const { return colorFormat_; }
    const Texture& color() const { return color_; }
    // The depth (window depth, 0 near .. 1 far) with Depth::Texture; an empty texture otherwise.
    const Texture& depthTexture() const { return depthTexture_; }
    int width() const { return width_; }
    int height() const { return height_; }

  private:
    GLenum colorFormat_;
    Depth depthKind_;
    GlHandle<detail::deleteFramebuffer> fbo_;
    Texture color_;
    Renderbuffer depth_;
    Texture depthTexture_;
    int width_ = 0;
    int height_ = 0;
};

// Copies the colour of `from` into `to` (same size, formats of the same bytes per texel, e.g.
// GL_SRGB8_ALPHA8 into GL_RGBA8) byte for byte: no decoding, no encoding. glCopyImageSubData
// where the driver has it (GL 4.3, ARB_copy_image), else (or with ByteCopy::Blit, which the
// test of both uses) a blit with GL_FRAMEBUFFER_SRGB off. In the browser (WebGL2) a blit, between
// targets that encode alike only (common/gl/encoded_copy.hpp copies the others).
enum class ByteCopy { Fastest, Blit };
void copyColorBytes(const Framebuffer& from, const Framebuffer& to,
                    ByteCopy how = ByteCopy::Fastest);

}  // namespace water
