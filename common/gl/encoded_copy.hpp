// The browser build's copy of an sRGB picture's bytes into a target that does not encode (an
// RGBA8 texture, the canvas). WebGL2 has no GL_FRAMEBUFFER_SRGB switch: a blit from an sRGB
// texture decodes it, and a draw samples it decoded. So this draw samples the picture and
// encodes each value back (shaders/common/encoded_copy.frag): the 8-bit round trip gives the
// stored byte again. On the desktop a blit with the encoding off does the same.
#pragma once

#include "common/gl/gl_objects.hpp"
#include "common/gl/mesh.hpp"
#include "common/gl/shader.hpp"

namespace water {

class EncodedCopy {
  public:
    explicit EncodedCopy(ShaderLibrary& shaders);
    // Writes the bytes of `picture` (GL_SRGB8_ALPHA8, width x height) into the framebuffer
    // `target` (0: the canvas), whose colour does not encode. Leaves `target` bound.
    void draw(const Texture& picture, GLuint target, int width, int height) const;

  private:
    const Program* copy_;
    FullscreenTriangle triangle_;
};

}  // namespace water
