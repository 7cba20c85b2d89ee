// Chapter 07's three floating objects: what each is, what it is made of, where it floats and
// the hull it floats on (floating.hpp).
#pragma once

#include "chapters/02_reflection_refraction/pool_scene.hpp"
#include "chapters/07_animated_water/floating.hpp"

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <vector>

namespace water {

struct FloatingObject {
    PoolScene::Shape shape;
    const char* material;  // a materialPreset
    glm::vec3 meshScale;   // the unit mesh scaled to the object's size
    glm::vec2 centre;      // where on the water (x, z) it floats, metres
    float yaw;             // its turn about the vertical, radians
    Hull hull;
};

// A ball (radius 0.3 m, half its height under water), a crate (0.8 x 0.3 x 0.6 m, of wood) and
// a swim ring (1.2 m across, outer radius 0.6 m, light): three footprints, three drafts.
std::vector<FloatingObject> floatingObjects();

}  // namespace water
