// Chapter 03 - The 3D noise volume
//
// One W x H x D volume of noise in four stages - random, block, smooth, turbulence - shown
// slice by slice in four panels and, as a 3D texture that repeats, on the water.
//
// Read with: docs/03_noise.md
// Builds on: chapter 02 (the pool, its passes and its water: PoolWater).
// New in this chapter: noise.cpp (the four stages), fast_noise.cpp (the same values, fast),
// noise_texture.cpp, noisy_water.cpp (the volume on the water, the panels), nrrd.cpp.

#include "chapters/03_noise/noisy_water.hpp"

namespace {

class Noise final : public water::NoisyWater {
  public:
    water::ChapterInfo info() const override {
        return {"03_noise",
                "03 Noise",
                "A 3D noise volume in four stages - random, block, smooth, turbulence - shown "
                "as slices and on the water.",
                views(),
                {{"--export-noise", "FILE.nrrd",
                  "write the turbulence volume as NRRD (floats, for ParaView or 3D Slicer)"}},
                // Both are uniforms or switches: the volume is not rebuilt.
                {{"noise.onWater=0", "noise.panels=off"}, ""}};
    }

    void setup(water::SetupContext& context) override {
        NoisyWater::setup(context);
        exportNoise(context.options.extraValue("--export-noise"));  // when asked for
    }
};

}  // namespace

int main(int argc, char** argv) {
    return water::run<Noise>(argc, argv);
}
