// Chapter 05 - Normals from the height field, and sun glints on the waves
//
// The surface normal estimated from chapter 04's heights - the course paper's three points,
// forward and central differences, the exact normal - and the water lit by the sun with
// chapter 01's ADS terms.
//
// Read with: docs/05_wave_normals.md
// Builds on: chapter 04 (the waves in the noise volume: SineWaveWater).
// New in this chapter: height_normals.cpp (the estimates, unit-tested for their error orders),
// lit_waves.cpp (the normals and the sun on the water), normals.glsl, water.frag.

#include "chapters/05_wave_normals/lit_waves.hpp"

namespace {

class WaveNormals final : public water::LitWaves {
  public:
    water::ChapterInfo info() const override {
        return {
            "05_wave_normals",
            "05 Wave normals",
            "Surface normals estimated from the height volume - three points, forward and "
            "central differences, exact - and the sun's glints on the waves.",
            views(),
            {},
            {{"lighting.specular=0", "lighting.diffuse=0", "waves.plot=on", "waves.slicePanel=on"},
             ""}};
    }
};

}  // namespace

int main(int argc, char** argv) {
    return water::run<WaveNormals>(argc, argv);
}
