// The literal reference for the noise volume: a direct, per-texel transcription
// of the definition in chapters/03_noise/noise.hpp, written to be read and trusted rather
// than to be fast. Test-only (used by tests/unit/test_noise.cpp and
// bench/bench_noise.cpp). Arithmetic is in double.
#pragma once

#include <cmath>
#include <cstdint>
#include <random>

#include "chapters/03_noise/noise.hpp"

namespace water::reference {

// 1. random: draw in order x fastest, then y, then z; value = (gen() >> 8) / 2^24.
inline NoiseVolume randomVolume(NoiseSize size, std::uint32_t seed) {
    NoiseVolume r;
    r.width = size.width;
    r.height = size.height;
    r.depth = size.depth;
    r.values.resize(static_cast<std::size_t>(size.width) * static_cast<std::size_t>(size.height) *
                    static_cast<std::size_t>(size.depth));
    std::mt19937 gen(seed);
    for (int z = 0; z < size.depth; ++z) {
        for (int y = 0; y < size.height; ++y) {
            for (int x = 0; x < size.width; ++x) {
                const auto bits = gen() >> 8;
                r.at(x, y, z) = static_cast<float>(static_cast<double>(bits) / 16777216.0);
            }
        }
    }
    return r;
}

// 2. block: b_s(x,y,z) = r[x/s, y/s, z/s].
inline double blockAt(const NoiseVolume& r, int x, int y, int z, int s) {
    return r.at(x / s, y / s, z / s);
}

// 3. smooth: trilinear interpolation of the level lattice r[0..N/s) at
// (x/s, y/s, z/s). Per axis: i = floor(p/s), frac = p/s - floor(p/s), and the
// neighbour i-1 wraps to N/s - 1 when i = 0.
inline double smoothAt(const NoiseVolume& r, int x, int y, int z, int s) {
    const int cellsX = r.width / s;
    const int cellsY = r.height / s;
    const int cellsZ = r.depth / s;

    const double px = static_cast<double>(x) / s;
    const double py = static_cast<double>(y) / s;
    const double pz = static_cast<double>(z) / s;

    const int x1 = static_cast<int>(std::floor(px));
    const int y1 = static_cast<int>(std::floor(py));
    const int z1 = static_cast<int>(std::floor(pz));
    const double fractX = px - std::floor(px);
    const double fractY = py - std::floor(py);
    const double fractZ = pz - std::floor(pz);

    const int x2 = (x1 - 1 + cellsX) % cellsX;
    const int y2 = (y1 - 1 + cellsY) % cellsY;
    const int z2 = (z1 - 1 + cellsZ) % cellsZ;

    double value = 0.0;
    value += fractX * fractY * fractZ * r.at(x1, y1, z1);
    value += (1 - fractX) * fractY * fractZ * r.at(x2, y1, z1);
    value += fractX * (1 - fractY) * fractZ * r.at(x1, y2, z1);
    value += (1 - fractX) * (1 - fractY) * fractZ * r.at(x2, y2, z1);
    value += fractX * fractY * (1 - fractZ) * r.at(x1, y1, z2);
    value += (1 - fractX) * fractY * (1 - fractZ) * r.at(x2, y1, z2);
    value += fractX * (1 - fractY) * (1 - fractZ) * r.at(x1, y2, z2);
    value += (1 - fractX) * (1 - fractY) * (1 - fractZ) * r.at(x2, y2, z2);
    return value;
}

// 4. turbulence: sum over s = zoom, zoom/2, ..., 1 of smooth_s * s, over 2 * zoom.
inline double turbulenceAt(const NoiseVolume& r, int x, int y, int z, int zoom) {
    double value = 0.0;
    for (int s = zoom; s >= 1; s /= 2) {
        value += smoothAt(r, x, y, z, s) * s;
    }
    return value / (2.0 * zoom);
}

// Whole volumes, one call per texel.
inline NoiseVolume blockVolume(const NoiseVolume& r, int s) {
    NoiseVolume out = r;
    for (int z = 0; z < r.depth; ++z) {
        for (int y = 0; y < r.height; ++y) {
            for (int x = 0; x < r.width; ++x) {
                out.at(x, y, z) = static_cast<float>(blockAt(r, x, y, z, s));
            }
        }
    }
    return out;
}

inline NoiseVolume smoothVolume(const NoiseVolume& r, int s) {
    NoiseVolume out = r;
    for (int z = 0; z < r.depth; ++z) {
        for (int y = 0; y < r.height; ++y) {
            for (int x = 0; x < r.width; ++x) {
                out.at(x, y, z) = static_cast<float>(smoothAt(r, x, y, z, s));
            }
        }
    }
    return out;
}

inline NoiseVolume turbulenceVolume(const NoiseVolume& r, int zoom) {
    NoiseVolume out = r;
    for (int z = 0; z < r.depth; ++z) {
        for (int y = 0; y < r.height; ++y) {
            for (int x = 0; x < r.width; ++x) {
                out.at(x, y, z) = static_cast<float>(turbulenceAt(r, x, y, z, zoom));
            }
        }
    }
    return out;
}

}  // namespace water::reference
