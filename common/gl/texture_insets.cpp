#include "common/gl/texture_insets.hpp"

namespace water {

TextureInsets::TextureInsets(ShaderLibrary& shaders)
    : program_(&shaders.load("common/fullscreen.vert", "common/inset.frag")) {}

void TextureInsets::draw(const Texture& texture, int x, int y, int width, int height) const {
    glDisable(GL_DEPTH_TEST);
    glViewport(x, y, width, height);
    program_->use();
    texture.bind(0);
    program_->set("image", 0);
    program_->set("sizeInPixels", glm::vec2(static_cast<float>(width), static_cast<float>(height)));
    triangle_.draw();
    glEnable(GL_DEPTH_TEST);
}

}  // namespace water
