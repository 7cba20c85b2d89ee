// Anti-aliased edges, made after a picture is drawn (shaders/common/edge_smoothing.frag): the
// steps of each edge are found from the brightness of the pixels, and the pixels on them mixed
// with their neighbours across the edge, as in FXAA. Chosen over multisampling for its cost on
// a CPU rasteriser (docs/01_ads_lighting.md): two passes over the picture, the first
// (five fetches a pixel) marks the edges in the stencil, the second smooths only those.
#pragma once

#include "common/gl/gl_objects.hpp"
#ifdef __EMSCRIPTEN__
#include "common/gl/encoded_copy.hpp"
#endif
#include "common/gl/mesh.hpp"
#include "common/gl/shader.hpp"

namespace water {

class EdgeSmoothing {
  public:
    explicit EdgeSmoothing(ShaderLibrary& shaders);
    // Smooths the edges of `picture` (its colour GL_SRGB8_ALPHA8 or GL_RGBA8, its depth and
    // stencil free to use) in place. Needs GL_FRAMEBUFFER_SRGB off: it writes display values
    // (in the browser, where an sRGB target always encodes, it writes linear light there).
    void apply(const Framebuffer& picture);

  private:
    const Program* findEdges_;
    const Program* smooth_;
#ifdef __EMSCRIPTEN__
    EncodedCopy copy_;  // the picture's bytes into bytes_ (a WebGL2 blit would decode them)
#endif
    Framebuffer bytes_;  // the picture's bytes, read while the picture is written
    FullscreenTriangle triangle_;
};

}  // namespace water
