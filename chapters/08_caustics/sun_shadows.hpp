// Shadows of the sun on the complete scene: two depth maps of the pool's solids, one seen from
// the sun (what stands in its light above the water) and one seen along the light's way under
// the water, refracted by the flat surface (what stands in it there). A point is lit where it is
// the nearest thing to the light in them: above the water, in the sun's map; under it, both at
// the point where its light came through the surface (in the sun's map) and at the point itself
// (in the map under the water).
//
// The pure part: the orthographic view that covers a box of the pool along a direction of light,
// and the matrix that takes a point to its texture coordinate and depth in the map.
#pragma once

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

namespace water {

// An orthographic view along the light, looking the way it travels.
struct LightView {
    glm::mat4 view{1.0f};
    glm::mat4 projection{1.0f};
};

// The tightest orthographic view from `towardsLight` (unit; the way the light comes from) that
// holds every point of the box centre +- halfSize.
LightView lightView(glm::vec3 towardsLight, glm::vec3 centre, glm::vec3 halfSize);

// The matrix that takes a world point to (s, t, depth) in [0, 1]^3 of the map drawn with `light`.
glm::mat4 shadowTextureMatrix(const LightView& light);

}  // namespace water
