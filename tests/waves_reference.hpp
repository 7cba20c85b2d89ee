// The literal reference for the height volume of chapters/04_sine_waves/waves.hpp: one texel at a
// time, straight from the definition, in double, with std::pow on the integer exponent. Written to
// be read and trusted rather than to be fast. Test-only (tests/unit/test_waves.cpp,
// bench/bench_waves.cpp).
#pragma once

#include <cmath>
#include <vector>

#include "chapters/03_noise/noise.hpp"
#include "chapters/04_sine_waves/waves.hpp"

namespace water::reference {

// W = A * (sin(phi*t - omega*(cos(theta)*x + sin(theta)*z) + c) + b)^p
inline double waveAt(const Wave& w, double x, double z, double t) {
    const double theta = w.directionDegrees * 3.14159265358979323846 / 180.0;
    const double u = w.timeFrequency * t -
                     w.spatialFrequency * (std::cos(theta) * x + std::sin(theta) * z) + w.phase;
    return w.amplitude * std::pow(std::sin(u) + w.bias, w.exponent);
}

// mix(turbulence, (sum - min)/(max - min), weight) at x = ((i+0.5)/W - 0.5)*L,
// z = ((j+0.5)/H - 0.5)*L (times the scale), t = k/D * 2 pi.
inline NoiseVolume waveVolume(const NoiseVolume& turbulence, const std::vector<Wave>& waves,
                              const WaveVolumeParams& params) {
    const double twoPi = 2.0 * 3.14159265358979323846;
    const WaveRange range = waveSumRange(waves);
    NoiseVolume out = turbulence;
    for (int k = 0; k < turbulence.depth; ++k) {
        for (int j = 0; j < turbulence.height; ++j) {
            for (int i = 0; i < turbulence.width; ++i) {
                const double x = ((i + 0.5) / turbulence.width - 0.5) * params.poolWidth;
                const double z = ((j + 0.5) / turbulence.height - 0.5) * params.poolWidth;
                const double t = static_cast<double>(k) / turbulence.depth * twoPi;
                double sum = 0.0;
                for (const Wave& w : waves) {
                    sum += waveAt(w, params.scale * x, params.scale * z, t);
                }
                const double normalised =
                    range.max > range.min ? (sum - range.min) / (range.max - range.min) : 0.5;
                const double weight = params.weight;
                out.at(i, j, k) = static_cast<float>((1.0 - weight) * turbulence.at(i, j, k) +
                                                     weight * normalised);
            }
        }
    }
    return out;
}

}  // namespace water::reference
