// The uniforms a lit object sets before it is drawn: its placement and its material. Scene
// vocabulary, kept out of the GL layer's Program, which knows only names and values.
#pragma once

#include "chapters/01_ads_lighting/lighting.hpp"
#include "common/gl/shader.hpp"

#include <glm/mat4x4.hpp>

namespace water {

// `model` and its `normalMatrix` (the inverse transpose, chapters/01_ads_lighting/lighting.hpp) on
// the current program.
void setModel(const Program& program, const glm::mat4& model);

// `material.ambient`, `.diffuse`, `.specular` and `.shininess` on the current program.
void setMaterial(const Program& program, const Material& material);

}  // namespace water
