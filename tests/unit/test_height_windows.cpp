// The CPU's windows on the GPU's height volume (chapters/07_animated_water/height_windows.hpp): the
// same values as sampling the whole volume, as half floats, wherever a window covers the sample.
#include "chapters/03_noise/noise.hpp"
#include "chapters/03_noise/volume_sampler.hpp"
#include "chapters/07_animated_water/height_windows.hpp"

#include <catch2/catch.hpp>

#include <glm/gtc/quaternion.hpp>

#include <algorithm>
#include <cmath>

using namespace water;
using Approx = Catch::Detail::Approx;

namespace {
// A small volume whose texels are not halves, so the rounding shows.
NoiseVolume testVolume() {
    NoiseVolume v{16, 16, 16, {}};
    v.values.resize(16 * 16 * 16);
    for (int k = 0; k < 16; ++k) {
        for (int j = 0; j < 16; ++j) {
            for (int i = 0; i < 16; ++i) {
                const auto x = static_cast<float>(i);
                const auto y = static_cast<float>(j);
                const auto z = static_cast<float>(k);
                v.at(i, j, k) = 0.5f + 0.3f * std::sin(0.7f * x + 1.3f * y) * std::cos(0.4f * z) +
                                0.0001234f * (x * y + z);
            }
        }
    }
    return v;
}
NoiseVolume roundedToHalves(NoiseVolume v) {
    for (float& x : v.values) {
        x = floatFromHalf(halfFromFloat(x));
    }
    return v;
}
}  // namespace

TEST_CASE("height windows: a window covers the texels a disc's samples read", "[windows]") {
    // 16 texels over 8 m: texel i's centre at ((i + 0.5)/16 - 0.5) * 8 = 0.5 i - 3.75 m, so
    // pool x lies at u = x/0.5 + 7.5 in texel units. A disc of 0.5 m around x = 0 spans
    // u = 6.5 .. 8.5: the linear filter reads texels 6..9; grown by one each side: 5..10.
    const TexelRect r = windowAround({16, 16, 16}, 8.0f, 1.0f, {{0.0f, 0.0f}, 0.5f});
    CHECK(r.x == 5);
    CHECK(r.width == 6);
    // Near the pool's edge the window runs past the volume's: it wraps (GL_REPEAT).
    const TexelRect edge = windowAround({16, 16, 16}, 8.0f, 1.0f, {{-3.9f, 0.0f}, 0.3f});
    CHECK(edge.x < 0);
}

TEST_CASE("height windows: the window follows noise.tiles", "[windows]") {
    // Two tiles across 8 m of 16 texels: s = (x/8 + 0.5) * 2, so u = s*16 - 0.5 = 4x + 15.5.
    // A disc of 0.25 m around x = 0 spans u = 14.5 .. 16.5: texels 14..17 (17 is texel 1 again);
    // grown by one each side: 13..18. (Without the tiles, u = 2x + 7.5 would give 5..10.)
    const TexelRect r = windowAround({16, 16, 16}, 8.0f, 2.0f, {{0.0f, 0.0f}, 0.25f});
    CHECK(r.x == 13);
    CHECK(r.width == 6);
    CHECK(r.y == 13);
    CHECK(r.height == 6);
    // Four tiles: a 1.5 m disc spans 24 texels, more than the volume: all 16 of them.
    const TexelRect all = windowAround({16, 16, 16}, 8.0f, 4.0f, {{1.0f, -2.0f}, 1.5f});
    CHECK(all.x == 0);
    CHECK(all.width == 16);
}

TEST_CASE("height windows: a hull reads the water within its read radius however it tilts",
          "[windows]") {
    // One column at (0.3, 0.4) m of a hull 2.4 m high: its bottom is at most
    // sqrt(0.3^2 + 0.4^2 + 1.2^2) = 1.3 m from the centre's vertical.
    const Hull column{{{{0.3f, 0.4f}, 1.0f}}, 2.4f, 500.0f};
    CHECK(hullReadRadius(column) == Approx(1.3f).epsilon(1e-6));
    // A crate 0.8 x 0.6 m, 0.3 m high, 2 x 2 columns at (+-0.2, +-0.15): sqrt(0.25^2 + 0.15^2).
    const Hull crate{boxHullSamples({0.4f, 0.3f}, 2), 0.3f, 600.0f};
    const float radius = hullReadRadius(crate);
    CHECK(radius == Approx(std::sqrt(0.0625f + 0.0225f)).epsilon(1e-6));
    // Where BuoyantBody::step reads: each column's bottom, centre + R (offset.x, -h/2, offset.z),
    // for tilts up to capsized; the farthest comes within 1% of the radius, none beyond it.
    float farthest = 0.0f;
    for (int a = 0; a < 64; ++a) {
        for (int b = 0; b < 32; ++b) {
            const glm::vec3 axis(std::cos(0.1f * static_cast<float>(a)), 0.0f,
                                 std::sin(0.1f * static_cast<float>(a)));
            const glm::quat turn = glm::angleAxis(0.1f * static_cast<float>(b), axis);
            for (const HullSample& s : crate.footprint) {
                const glm::vec3 bottom = turn * glm::vec3(s.offset.x, -0.15f, s.offset.y);
                farthest = std::max(farthest, std::hypot(bottom.x, bottom.z));
            }
        }
    }
    CHECK(farthest <= radius * (1.0f + 1e-6f));
    CHECK(farthest >= 0.99f * radius);
}

TEST_CASE("height windows: inside a window, the sample of the whole volume as halves",
          "[windows]") {
    const NoiseVolume volume = testVolume();
    const NoiseVolume halves = roundedToHalves(volume);
    const NoiseSize size = volume.size();
    const std::vector<TexelRect> rects = {windowAround(size, 8.0f, 1.0f, {{-1.0f, 2.0f}, 0.8f}),
                                          windowAround(size, 8.0f, 1.0f, {{-3.9f, -3.9f}, 0.3f})};
    HeightWindows windows(size, rects);
    for (int z = size.depth - 1; z >= 0; --z) {  // any order
        windows.take(z, volume.values.data() + 16 * 16 * static_cast<std::size_t>(z));
    }
    auto str = [](float x, float zPool, float r) {
        return glm::vec3(x / 8.0f + 0.5f, zPool / 8.0f + 0.5f, r);
    };
    int compared = 0;
    for (int n = 0; n < 200; ++n) {
        const float a = 0.031f * static_cast<float>(n);
        // Around the first centre, and around the corner where the window wraps.
        const glm::vec3 p1 = str(-1.0f + 0.7f * std::sin(a), 2.0f + 0.7f * std::cos(1.7f * a),
                                 0.013f * static_cast<float>(n));
        const glm::vec3 p2 = str(-3.9f + 0.25f * std::sin(3.1f * a), -3.9f + 0.25f * std::cos(a),
                                 1.0f - 0.007f * static_cast<float>(n));
        for (const glm::vec3& p : {p1, p2}) {
            CHECK(windows.sample(p) == sampleVolumeLinear(halves, p));  // the same bits
            ++compared;
        }
    }
    CHECK(compared == 400);
    // Rounded: the windows hold what the texture holds, not the floats it was made from.
    const glm::vec3 centre = str(-1.0f, 2.0f, 0.5f / 16.0f);
    CHECK(windows.sample(centre) != sampleVolumeLinear(volume, centre));
    CHECK(windows.sample(centre) == Approx(sampleVolumeLinear(volume, centre)).margin(5e-4));
    // Far from every window: refused, not made up.
    CHECK_THROWS_AS(windows.sample(str(2.5f, -1.0f, 0.5f)), std::out_of_range);
}

TEST_CASE("height windows: a window wider than the volume is refused", "[windows]") {
    CHECK_THROWS_AS(HeightWindows({16, 16, 16}, {TexelRect{0, 0, 17, 4}}), std::invalid_argument);
    CHECK_THROWS_AS(HeightWindows({16, 16, 16}, {TexelRect{0, 0, 0, 4}}), std::invalid_argument);
}

TEST_CASE("height windows: the texels are kept as halves", "[windows]") {
    // 5 x 6 texels of 16 slices, two bytes each (floats would take 3840).
    const HeightWindows one({16, 16, 16}, {TexelRect{3, -2, 5, 6}});
    CHECK(one.bytes() == 5 * 6 * 16 * 2);
    // Chapter 07's three hulls (chapters/07_animated_water/floating_objects.cpp) in its 256^3
    // volume over the 8 m pool: the ball's 6 x 6 columns of 0.1 m reach (0.25, 0.15) m, and it is
    // 0.6 m high, so it reads within sqrt(0.085 + 0.09) = 0.418 m; the three windows take under 2
    // MiB.
    const std::vector<std::pair<glm::vec2, Hull>> hulls = {
        {{-2.5f, 2.4f}, Hull{discHullSamples(0.3f, 6), 0.6f, 500.0f}},
        {{2.4f, -2.6f}, Hull{boxHullSamples({0.4f, 0.3f}, 4), 0.3f, 600.0f}},
        {{-2.6f, -0.2f}, Hull{discHullSamples(0.6f, 8), 0.32f, 300.0f}}};
    CHECK(hullReadRadius(hulls[0].second) == Approx(std::sqrt(0.175f)).epsilon(1e-5));
    const NoiseSize size{256, 256, 256};
    std::vector<TexelRect> rects;
    for (const auto& [centre, hull] : hulls) {
        rects.push_back(windowAround(size, 8.0f, 1.0f, {centre, hullReadRadius(hull)}));
    }
    const HeightWindows ch07(size, rects);
    CHECK(ch07.bytes() < 2u << 20);
    CHECK(ch07.bytes() > 1u << 20);
}
