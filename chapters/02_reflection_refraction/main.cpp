// Chapter 02 - Reflection and refraction through framebuffers
//
// A flat water plane over a tiled pool: two offscreen passes render the world mirrored in the
// plane and the world beyond it, and the water samples both where it lies on the screen.
//
// Read with: docs/02_reflection_refraction.md
// Builds on: chapter 01 (its ADS terms and materials light the pool).
// New in this chapter: pool_scene.cpp (the pool), pool_water.cpp (the passes, the
// framebuffers, the clip planes), water_math.cpp (the mirror matrix), the shaders.

#include "chapters/02_reflection_refraction/pool_water.hpp"

namespace {

class ReflectionRefraction final : public water::PoolWater {
  public:
    water::ChapterInfo info() const override {
        return {"02_reflection_refraction",
                "02 Reflection and refraction",
                "Two offscreen passes - the mirrored world and the world beyond the surface - "
                "sampled by the water plane.",
                views(),
                {},
                {{},
                 "the scenes differ: chapter 01 lights objects on a ground plane, this chapter is "
                 "the pool, so no setting of it looks like chapter 01"}};
    }
};

}  // namespace

int main(int argc, char** argv) {
    return water::run<ReflectionRefraction>(argc, argv);
}
