// The height volume of the wave chapters made straight into a texture: the noise's turbulence
// streamed from its lattice once more, each slice mixed with the waves (WaveSliceMixer) on its
// way to the GPU, so no 64 MiB volume of floats is kept on the CPU.
#pragma once

#include "chapters/03_noise/noise_texture.hpp"
#include "chapters/04_sine_waves/waves.hpp"

#include <vector>

namespace water {

// What the texture holds: the mean of its values and their least and greatest.
struct WaveTextureStats {
    float mean = 0.5f;
    float min = 0.0f;
    float max = 1.0f;
};

// Fills `texture` with mix(turbulence, normalised wave sum, params.weight)
// (chapters/04_sine_waves/waves.hpp) and returns what it holds. `then`, if given, sees each
// finished slice too (chapter 07 keeps a few windows of it on the CPU:
// chapters/07_animated_water/height_windows.hpp).
WaveTextureStats buildWaveTexture(NoiseTexture& texture, const RandomLattice& lattice, int zoom,
                                  const std::vector<Wave>& waves, const WaveVolumeParams& params,
                                  const SliceFinish& then = {});

}  // namespace water
