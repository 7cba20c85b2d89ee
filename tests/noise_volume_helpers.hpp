// Small helpers the noise tests share (tests/unit/test_noise.cpp, test_fast_noise.cpp): a volume
// of one value, the generator's raw output as the random stage's value, and the largest
// difference between two volumes.
#pragma once

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "chapters/03_noise/noise.hpp"

namespace water::testing {

inline NoiseVolume filledVolume(int w, int h, int d, float value) {
    NoiseVolume v;
    v.width = w;
    v.height = h;
    v.depth = d;
    v.values.assign(
        static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * static_cast<std::size_t>(d),
        value);
    return v;
}

// (bits >> 8) / 2^24 for one raw 32-bit mt19937 output.
inline float unitFromRaw(std::uint32_t raw) {
    return static_cast<float>(raw >> 8) / 16777216.0f;
}

inline float maxAbsDifference(const NoiseVolume& a, const NoiseVolume& b) {
    REQUIRE(a.values.size() == b.values.size());
    float worst = 0.0f;
    for (std::size_t i = 0; i < a.values.size(); ++i) {
        worst = std::max(worst, std::abs(a.values[i] - b.values[i]));
    }
    return worst;
}

}  // namespace water::testing
