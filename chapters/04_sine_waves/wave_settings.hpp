// The waves' parameters: what chapter 04 declares and the frozen WaveField (chapters 05-08)
// declares the same way, so both read the same table (waves.*, wave1.* ... wave8.*).
// Pure C++, unit-tested (tests/unit/test_wave_settings.cpp).
#pragma once

#include "chapters/04_sine_waves/waves.hpp"
#include "common/core/params.hpp"

#include <array>
#include <vector>

namespace water {

struct WaveSettings {
    // Values come from declareWaveSettings(); the members only hold them.
    int preset = 0;  // an index into wavePresetNames()
    int count = 0;   // how many of `waves` are summed
    std::array<Wave, kMaxWaves> waves;
    WaveVolumeParams build;  // weight and scale (poolWidth is the builder's)
    bool tileable = false;
    float height = 0.0f;  // metres from the volume's lowest to its highest value
    bool onWater = false, animate = false, displace = false, wireframe = false;
    bool plot = false, slicePanel = false;
    int grid = 0;

    // Writes the preset's waves into `waves` (the rest zero) and its size into `count`.
    void applyPreset();
};

// Declares every setting (`panelsByDefault`: waves.plot and waves.slicePanel on at first) and
// applies the default preset. waves.height is a shader uniform; everything else is read on the
// CPU. Changing waves.preset writes wave1-8 and waves.count.
void declareWaveSettings(Params& params, WaveSettings& settings, bool panelsByDefault);

}  // namespace water
