// Chapter 04 - Sine waves built into the noise volume
//
// A sum of sines, W_i = A_i (sin(phi_i t - omega_i (cos th_i x + sin th_i z) + c_i) + b_i)^p_i,
// built into the noise volume, whose third axis becomes time: the water moves, a plot shows
// each wave and their sum, and a grid can be displaced by the heights.
//
// Read with: docs/04_sine_waves.md
// Builds on: chapter 03 (the noise volume on chapter 02's water: NoisyWater).
// New in this chapter: waves.cpp (the waves, their ranges, tiling), wave_settings.cpp,
// wave_texture.cpp (the height volume), sine_wave_water.cpp, wave_plot.cpp, water.vert.

#include "chapters/04_sine_waves/sine_wave_water.hpp"

namespace {

class SineWaves final : public water::SineWaveWater {
  public:
    water::ChapterInfo info() const override {
        return {"04_sine_waves",
                "04 Sine waves",
                "Sine waves summed and built into the noise volume, whose third axis is time: "
                "the water moves, and a plot shows each wave and their sum.",
                views(),
                {},
                {{"waves.onWater=off", "waves.displace=off", "waves.plot=off",
                  "waves.slicePanel=off", "noise.panels=on", "noise.onWater=0.8"},
                 ""}};
    }

    void ui() override { showWavesAsBuilt(); }
};

}  // namespace

int main(int argc, char** argv) {
    return water::run<SineWaves>(argc, argv);
}
