// A hidden window with an OpenGL 3.3 core context for the tests that run on the real driver
// (llvmpipe in CI). Tests with a context carry the ctest label "gl".
#pragma once

#include "common/gl/gl_objects.hpp"
#include "common/gl/shader.hpp"

#include <glm/vec4.hpp>

#include <functional>
#include <string>
#include <vector>

namespace water::test {

// Makes the shared test context current (created on first use).
void requireGlContext();

// The configured shader root (shaders/), for #include "common/...".
std::string shaderRoot();

// Evaluates GLSL over a grid of inputs on the GPU. `inputs[k][i]` is the k-th vec4 input of
// case i (the shader reads it as `in0`, `in1`, ...); `body` computes `vec4 result`. The
// shader includes `include` (e.g. "01_ads_lighting/lighting.glsl") first. Returns one vec4 per
// case, rendered into a float texture and read back. `declarations` go before main() (e.g. a
// sampler); `bind` is called with the program in use and the first free texture unit, to bind what
// they need.
std::vector<glm::vec4> evaluateGlsl(
    const std::string& include, const std::string& body,
    const std::vector<std::vector<glm::vec4>>& inputs, const std::string& declarations = "",
    const std::function<void(const Program&, int firstFreeUnit)>& bind = {});

// Chapters 06-08's height map (shaders/06_fresnel_fog/height_map.frag) of a 3D height volume of
// width x height texels at one slice coordinate: GL_R32F, GL_LINEAR, GL_REPEAT, as WaveField
// draws it. Leaves the default framebuffer bound.
Framebuffer drawHeightMap(const Texture& volume, int width, int height, float sliceCoordinate);

}  // namespace water::test
