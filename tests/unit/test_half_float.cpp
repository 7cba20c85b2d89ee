// Tests of the half floats the noise textures hold (chapters/03_noise/half_float.hpp): values
// worked out by hand, every half's round trip, the error bound on noise values, and the bulk
// conversion against the one-by-one one.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "chapters/03_noise/fast_noise.hpp"
#include "chapters/03_noise/half_float.hpp"

using water::NoiseSize;

TEST_CASE("half floats: values worked out by hand", "[noise]") {
    using water::floatFromHalf;
    using water::halfFromFloat;
    // binary16: sign, 5 exponent bits (bias 15), 10 mantissa bits.
    CHECK(halfFromFloat(0.0f) == 0x0000);
    CHECK(halfFromFloat(-0.0f) == 0x8000);
    CHECK(halfFromFloat(1.0f) == 0x3c00);      // exponent 15, mantissa 0
    CHECK(halfFromFloat(0.5f) == 0x3800);      // exponent 14
    CHECK(halfFromFloat(-2.0f) == 0xc000);     // sign, exponent 16
    CHECK(halfFromFloat(65504.0f) == 0x7bff);  // the largest half: 2^15 * (2 - 2^-10)
    // 0.1 = 1.6 * 2^-4: exponent 11, mantissa 0.6 * 1024 = 614.4 -> 614 = 0x266.
    CHECK(halfFromFloat(0.1f) == 0x2e66);
    // 1/3 = 1.333.. * 2^-2: exponent 13, mantissa 341.33 -> 341 = 0x155.
    CHECK(halfFromFloat(1.0f / 3.0f) == 0x3555);
    // Ties go to the even mantissa: 1 + 2^-11 lies halfway between 1 (0x3c00) and
    // 1 + 2^-10 (0x3c01); 1 + 3 * 2^-11 halfway between 0x3c01 and 0x3c02. Above 2048 the
    // step is 2: 2049 -> 2048 (0x6800), 2051 -> 2052 (0x6802).
    CHECK(halfFromFloat(1.0f + 0x1p-11f) == 0x3c00);
    CHECK(halfFromFloat(1.0f + 3.0f * 0x1p-11f) == 0x3c02);
    CHECK(halfFromFloat(2049.0f) == 0x6800);
    CHECK(halfFromFloat(2051.0f) == 0x6802);
    // Just below a tie rounds down, just above rounds up.
    CHECK(halfFromFloat(std::nextafter(1.0f + 3.0f * 0x1p-11f, 0.0f)) == 0x3c01);
    CHECK(halfFromFloat(std::nextafter(1.0f + 0x1p-11f, 2.0f)) == 0x3c01);
    // Subnormals count units of 2^-24; 2^-14 is the smallest normal.
    CHECK(halfFromFloat(0x1p-14f) == 0x0400);
    CHECK(halfFromFloat(0x1p-24f) == 0x0001);
    CHECK(halfFromFloat(1023.0f * 0x1p-24f) == 0x03ff);
    CHECK(halfFromFloat(0x1p-25f) == 0x0000);         // half a unit: tie, to even (0)
    CHECK(halfFromFloat(3.0f * 0x1p-25f) == 0x0002);  // 1.5 units: tie, to even (2)
    CHECK(halfFromFloat(-0x1p-24f) == 0x8001);
    CHECK(halfFromFloat(std::nextafter(0x1p-14f, 0.0f)) == 0x0400);  // rounds up to normal
    // Beyond the range: 65520 is halfway to 65536, and rounds (to even) to infinity.
    CHECK(halfFromFloat(65519.0f) == 0x7bff);
    CHECK(halfFromFloat(65520.0f) == 0x7c00);
    CHECK(halfFromFloat(1e10f) == 0x7c00);
    CHECK(halfFromFloat(std::numeric_limits<float>::infinity()) == 0x7c00);
    CHECK(halfFromFloat(-std::numeric_limits<float>::infinity()) == 0xfc00);
    CHECK(halfFromFloat(std::numeric_limits<float>::quiet_NaN()) == 0x7e00);

    CHECK(floatFromHalf(0x3c00) == 1.0f);
    CHECK(floatFromHalf(0xc000) == -2.0f);
    CHECK(floatFromHalf(0x3555) == 0.333251953125f);  // (1 + 341/1024) / 4
    CHECK(floatFromHalf(0x7bff) == 65504.0f);
    CHECK(floatFromHalf(0x0001) == 0x1p-24f);
    CHECK(floatFromHalf(0x03ff) == 1023.0f * 0x1p-24f);
    CHECK(std::signbit(floatFromHalf(0x8000)));
    CHECK(floatFromHalf(0x7c00) == std::numeric_limits<float>::infinity());
    CHECK(floatFromHalf(0xfc00) == -std::numeric_limits<float>::infinity());
    CHECK(std::isnan(floatFromHalf(0x7e00)));
}

TEST_CASE("half floats: every half survives the round trip", "[noise]") {
    bool same = true;
    for (std::uint32_t h = 0; h <= 0xffffu; ++h) {
        const auto half = static_cast<std::uint16_t>(h);
        const bool nan = (h & 0x7c00u) == 0x7c00u && (h & 0x3ffu) != 0;
        if (nan) {
            same = same && std::isnan(water::floatFromHalf(half));
        } else {
            same = same && water::halfFromFloat(water::floatFromHalf(half)) == half;
        }
    }
    CHECK(same);
}

TEST_CASE("half floats: noise values move by at most 2^-12, relatively 2^-11", "[noise]") {
    // In [2^-1, 1) the halves are 2^-11 apart, so the nearest is at most 2^-12 away; each
    // octave below halves both. Every float in [0, 1) with a step of 2^-20, and a volume.
    double worst = 0.0, worstRelative = 0.0;
    auto measure = [&](float v) {
        const float back = water::floatFromHalf(water::halfFromFloat(v));
        const double error = std::abs(static_cast<double>(back) - static_cast<double>(v));
        worst = std::max(worst, error);
        if (v >= 0x1p-14f) {
            worstRelative = std::max(worstRelative, error / static_cast<double>(v));
        }
    };
    for (int i = 0; i < (1 << 20); ++i) {
        measure(static_cast<float>(i) * 0x1p-20f);
    }
    for (const float v : water::turbulenceVolume(NoiseSize{64, 64, 64}, 42, 16).values) {
        measure(v);
    }
    CHECK(worst <= 0x1p-12);
    CHECK(worst > 0x1p-13);  // the bound is reached, nearly: it is the right bound
    CHECK(worstRelative <= 0x1p-11);
}

TEST_CASE("half floats: the bulk conversion equals the one by one", "[noise]") {
    // Normal values, and each value outside the normal halves among them (which sends the whole
    // run down the careful path).
    std::vector<float> values;
    for (int i = 0; i < 1000; ++i) {
        values.push_back(0x1p-14f + static_cast<float>(i) * 0.001f);
    }
    const std::vector<float> specials{0.0f,
                                      -0.0f,
                                      1e-6f,
                                      0x1p-25f,
                                      3.0f * 0x1p-25f,
                                      65520.0f,
                                      -1e10f,
                                      std::numeric_limits<float>::quiet_NaN()};
    for (std::size_t k = 0; k <= specials.size(); ++k) {
        std::vector<float> run = values;
        if (k < specials.size()) {
            run[k * 97] = specials[k];
        }
        std::vector<std::uint16_t> halves(run.size());
        water::halvesFromFloats(run.data(), halves.data(), run.size());
        bool same = true;
        for (std::size_t i = 0; i < run.size(); ++i) {
            same = same && halves[i] == water::halfFromFloat(run[i]);
        }
        CAPTURE(k);
        CHECK(same);
    }
}
