// Debug views of textures in a corner of the screen (chapter 02's reflection and refraction
// textures, for example), drawn with shaders/common/inset.frag.
#pragma once

#include "common/gl/gl_objects.hpp"
#include "common/gl/mesh.hpp"
#include "common/gl/shader.hpp"

namespace water {

class TextureInsets {
  public:
    explicit TextureInsets(ShaderLibrary& shaders);
    // Draws `texture` in the rectangle (x, y, width, height) of the bound framebuffer, in
    // pixels from the bottom-left corner, with a thin frame.
    void draw(const Texture& texture, int x, int y, int width, int height) const;

  private:
    const Program* program_;
    FullscreenTriangle triangle_;
};

}  // namespace water
