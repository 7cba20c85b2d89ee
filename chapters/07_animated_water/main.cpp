// Chapter 07 - Animated water: time through the volume, light through the waves, floating
//
// The waves move through the volume's time axis, the sun shines through them under water,
// and three objects float on the same waves the GPU draws.
//
// Read with: docs/07_animated_water.md
// Builds on: chapter 06 (Fresnel, distortion and fog: OpticalWater).
// New in this chapter: floating.cpp (follow and buoyancy), height_windows.cpp (the CPU's view
// of the heights), underwater_light.cpp and .glsl, animated_water.cpp, scene.frag.

#include "chapters/07_animated_water/animated_water.hpp"

namespace {

class Animation final : public water::AnimatedWater {
  public:
    water::ChapterInfo info() const override {
        return {"07_animated_water",
                "07 Animated water",
                "The waves move through the volume's time axis, the sun shines through them "
                "under water, and three objects float on them.",
                views(),
                {},
                {{"sunlight.refracted=off", "float.objects=off", "fresnel.plot=on"}, ""}};
    }
};

}  // namespace

int main(int argc, char** argv) {
    return water::run<Animation>(argc, argv);
}
