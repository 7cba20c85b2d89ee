// Tests of the noise lesson (chapters/03_noise/noise.hpp): each stage against values worked out
// by hand and against the literal reference in tests/noise_reference.hpp. The fast generator is
// tested against this lesson in test_fast_noise.cpp.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <stdexcept>
#include <vector>

#include "chapters/03_noise/noise.hpp"
#include "tests/noise_reference.hpp"
#include "tests/noise_volume_helpers.hpp"

using water::NoiseSize;
using water::NoiseVolume;
using water::testing::filledVolume;
using water::testing::maxAbsDifference;
using water::testing::unitFromRaw;

namespace {

// Coordinate `c` on `axis` (0 = x, 1 = y, 2 = z) of the texel (u, v) in the other two.
float sampleOnAxis(const NoiseVolume& v, int axis, int c, int u, int w) {
    switch (axis) {
        case 0:
            return v.at(c, u, w);
        case 1:
            return v.at(u, c, w);
        default:
            return v.at(u, w, c);
    }
}

int axisSize(const NoiseVolume& v, int axis) {
    return axis == 0 ? v.width : (axis == 1 ? v.height : v.depth);
}

// Stage 4 of the lesson as a whole volume, slice by slice.
NoiseVolume lessonTurbulence(const NoiseVolume& r, int zoom) {
    NoiseVolume t = r;
    for (int z = 0; z < r.depth; ++z) {
        const std::vector<float> slice = water::turbulenceSlice(r, zoom, z);
        std::copy(slice.begin(), slice.end(),
                  t.values.begin() + static_cast<std::ptrdiff_t>(slice.size()) * z);
    }
    return t;
}

}  // namespace

TEST_CASE("random: the first mt19937 outputs, drawn x fastest", "[noise]") {
    // The standard's own anchor: the first output of a default-seeded
    // std::mt19937 (seed 5489) is 3499211612; 3499211612 >> 8 = 13668795.
    {
        std::mt19937 gen;
        REQUIRE(gen() == 3499211612u);
        const NoiseVolume r = water::randomVolume(NoiseSize{16, 16, 16}, 5489);
        CHECK(r.at(0, 0, 0) == 13668795.0f / 16777216.0f);
    }

    // Seed 42: outputs #0, #1, #2, #16 and #256 of std::mt19937(42) are
    // 1608637542, 3421126067, 4083286876, 2581769315 and 29859174, so after >> 8:
    // 6283740, 13363773, 15950339, 10085036 and 116637. In a 16^3 volume they sit
    // at (0,0,0), (1,0,0), (2,0,0), (0,1,0) (index 16) and (0,0,1) (index 256).
    std::mt19937 gen(42);
    std::vector<std::uint32_t> raw(257);
    for (auto& value : raw) {
        value = static_cast<std::uint32_t>(gen());
    }
    REQUIRE(raw[0] == 1608637542u);
    REQUIRE(raw[1] == 3421126067u);
    REQUIRE(raw[2] == 4083286876u);
    REQUIRE(raw[16] == 2581769315u);
    REQUIRE(raw[256] == 29859174u);

    const NoiseVolume r = water::randomVolume(NoiseSize{16, 16, 16}, 42);
    REQUIRE(r.values.size() == 4096u);
    CHECK(r.at(0, 0, 0) == 6283740.0f / 16777216.0f);  // 0.37454009...
    CHECK(r.at(1, 0, 0) == 13363773.0f / 16777216.0f);
    CHECK(r.at(2, 0, 0) == 15950339.0f / 16777216.0f);
    CHECK(r.at(0, 1, 0) == 10085036.0f / 16777216.0f);
    CHECK(r.at(0, 0, 1) == 116637.0f / 16777216.0f);
    CHECK(r.at(0, 0, 0) == unitFromRaw(raw[0]));
    CHECK(r.at(0, 0, 0) == Approx(0.3745400906));

    // Every value is a multiple of 2^-24 in [0, 1), and the layout is
    // x + W*(y + H*z) for a non-cubic volume too.
    const NoiseVolume big = water::randomVolume(NoiseSize{16, 32, 64}, 42);
    std::mt19937 again(42);
    bool allMatch = true;
    for (int z = 0; z < 64; ++z) {
        for (int y = 0; y < 32; ++y) {
            for (int x = 0; x < 16; ++x) {
                const float v = big.at(x, y, z);
                allMatch = allMatch && v == unitFromRaw(static_cast<std::uint32_t>(again())) &&
                           v >= 0.0f && v < 1.0f && v * 16777216.0f == std::floor(v * 16777216.0f);
            }
        }
    }
    CHECK(allMatch);
    CHECK(big.values == water::reference::randomVolume(NoiseSize{16, 32, 64}, 42).values);
}

TEST_CASE("random: same seed same volume, other seed different", "[noise]") {
    const NoiseSize size{32, 16, 64};
    CHECK(water::randomVolume(size, 7).values == water::randomVolume(size, 7).values);
    CHECK(water::randomVolume(size, 7).values != water::randomVolume(size, 8).values);
    CHECK(water::randomVolume(size).values == water::randomVolume(size, 42).values);

    const NoiseVolume a = lessonTurbulence(water::randomVolume(size, 7), 8);
    const NoiseVolume b = lessonTurbulence(water::randomVolume(size, 7), 8);
    const NoiseVolume c = lessonTurbulence(water::randomVolume(size, 8), 8);
    CHECK(a.values == b.values);
    CHECK(maxAbsDifference(a, c) > 0.01f);
}

TEST_CASE("block: each texel is its lattice value", "[noise]") {
    const NoiseVolume r = water::randomVolume(NoiseSize{32, 16, 64}, 3);

    // By hand: zoom 4 at (13, 7, 30) reads r[13/4, 7/4, 30/4] = r[3, 1, 7].
    CHECK(water::blockVolume(r, 4).at(13, 7, 30) == r.at(3, 1, 7));

    for (int zoom : {1, 2, 8, 16}) {
        CAPTURE(zoom);
        const NoiseVolume b = water::blockVolume(r, zoom);
        bool ok = true;
        for (int z = 0; z < r.depth; ++z) {
            for (int y = 0; y < r.height; ++y) {
                for (int x = 0; x < r.width; ++x) {
                    ok = ok && b.at(x, y, z) == r.at(x / zoom, y / zoom, z / zoom);
                }
            }
        }
        CHECK(ok);
        CHECK(b.values == water::reference::blockVolume(r, zoom).values);
    }
    // Zoom 1 is the identity.
    CHECK(water::blockVolume(r, 1).values == r.values);
}

TEST_CASE("smooth: a point worked out by hand", "[noise]") {
    // 16^3, zoom 8: the level lattice is r restricted to [0,2)^3. Put
    // r[a,b,c] = (1 + a + 2b + 4c) / 16 there and 15/16 everywhere else (values
    // the level must never read).
    NoiseVolume r = filledVolume(16, 16, 16, 15.0f / 16.0f);
    for (int c = 0; c < 2; ++c) {
        for (int b = 0; b < 2; ++b) {
            for (int a = 0; a < 2; ++a) {
                r.at(a, b, c) = static_cast<float>(1 + a + 2 * b + 4 * c) / 16.0f;
            }
        }
    }
    const NoiseVolume s = water::smoothVolume(r, 8);

    // At p = (4, 12, 2):
    //   x: i = 4/8 = 0,  frac = 4/8 = 0.5,  neighbour i-1 wraps to 2-1 = 1
    //   y: j = 12/8 = 1, frac = 4/8 = 0.5,  neighbour 0
    //   z: k = 2/8 = 0,  frac = 2/8 = 0.25, neighbour wraps to 1
    // value = sum of wx * wy * wz * r[ax, by, cz] over the eight corners:
    //   .5*.5*.25*r[0,1,0] (3/16) + .5*.5*.25*r[1,1,0] (4/16)
    // + .5*.5*.25*r[0,0,0] (1/16) + .5*.5*.25*r[1,0,0] (2/16)
    // + .5*.5*.75*r[0,1,1] (7/16) + .5*.5*.75*r[1,1,1] (8/16)
    // + .5*.5*.75*r[0,0,1] (5/16) + .5*.5*.75*r[1,0,1] (6/16)
    // = (.0625 * (3+4+1+2) + .1875 * (7+8+5+6)) / 16 = (0.625 + 4.875) / 16
    // = 5.5 / 16 = 0.34375 (all terms dyadic, so exact in float).
    CHECK(s.at(4, 12, 2) == 0.34375f);
    CHECK(water::reference::smoothAt(r, 4, 12, 2, 8) == 0.34375);

    // At the lattice point p = (8, 0, 8) every frac is 0, so the value is the
    // wrapped neighbour: x: i = 1 -> 0; y: j = 0 -> 1; z: k = 1 -> 0, giving
    // r[0, 1, 0] = (1 + 0 + 2 + 0) / 16 = 3/16.
    CHECK(s.at(8, 0, 8) == 3.0f / 16.0f);
    // And at the origin all three neighbours wrap: r[1, 1, 1] = 8/16.
    CHECK(s.at(0, 0, 0) == 0.5f);
}

TEST_CASE("smooth: lattice points take the neighbour's value and match the reference", "[noise]") {
    const NoiseVolume r = water::randomVolume(NoiseSize{16, 32, 64}, 11);
    for (int zoom : {1, 2, 8, 16}) {
        CAPTURE(zoom);
        const NoiseVolume s = water::smoothVolume(r, zoom);
        const int lx = r.width / zoom, ly = r.height / zoom, lz = r.depth / zoom;
        bool ok = true;
        for (int k = 0; k < lz; ++k) {
            for (int j = 0; j < ly; ++j) {
                for (int i = 0; i < lx; ++i) {
                    // frac = 0 on every axis: the whole weight is on r[i-1, j-1, k-1].
                    ok = ok && s.at(i * zoom, j * zoom, k * zoom) ==
                                   r.at((i + lx - 1) % lx, (j + ly - 1) % ly, (k + lz - 1) % lz);
                }
            }
        }
        CHECK(ok);
        CHECK(maxAbsDifference(s, water::reference::smoothVolume(r, zoom)) <= 1e-6f);
    }
}

TEST_CASE("turbulence: a case worked out by hand", "[noise]") {
    // 16^3, all zero except three texels; zoom 2 sums levels s = 2 and s = 1.
    NoiseVolume r = filledVolume(16, 16, 16, 0.0f);
    r.at(0, 7, 7) = 0.25f;
    r.at(7, 7, 7) = 0.75f;
    r.at(0, 15, 15) = 0.5f;
    // At p = (1, 0, 0):
    //   s = 2, lattice [0,8)^3: x: i = 0, frac 0.5, neighbour 7;
    //          y, z: i = 0, frac 0, neighbour 7.
    //          smooth_2 = 0.5 * r[0,7,7] + 0.5 * r[7,7,7] = 0.125 + 0.375 = 0.5
    //   s = 1, lattice [0,16)^3: frac is always 0; x: neighbour of 1 is 0;
    //          y, z: neighbour of 0 is 15. smooth_1 = r[0,15,15] = 0.5
    //   T = (smooth_2 * 2 + smooth_1 * 1) / (2 * 2) = 1.5 / 4 = 0.375
    CHECK(water::reference::turbulenceAt(r, 1, 0, 0, 2) == 0.375);
    const NoiseVolume t = lessonTurbulence(r, 2);
    CHECK(t.at(1, 0, 0) == Approx(0.375f).margin(1e-7));
    // p = (0, 0, 0): s = 2 reads r[7,7,7] alone (frac 0, all neighbours wrap)
    // = 0.75, s = 1 reads r[15,15,15] = 0: T = (0.75 * 2 + 0) / 4 = 0.375 too.
    CHECK(t.at(0, 0, 0) == Approx(0.375f).margin(1e-7));
    // p = (1, 0, 1): s = 2 gets z frac 0.5 between k = 0 and 7 (r = 0 at z = 0),
    // so smooth_2 = 0.5 * 0.5 = 0.25; s = 1 reads r[0, 15, 0] = 0.
    // T = (0.25 * 2) / 4 = 0.125.
    CHECK(t.at(1, 0, 1) == Approx(0.125f).margin(1e-7));
    CHECK(maxAbsDifference(t, water::reference::turbulenceVolume(r, 2)) <= 1e-6f);

    // A constant volume c: every smooth level is c, so T = c * (2Z - 1) / (2Z).
    for (int zoom : {1, 2, 4, 8, 16}) {
        CAPTURE(zoom);
        const NoiseVolume flat = lessonTurbulence(filledVolume(16, 32, 16, 0.5f), zoom);
        const float expected =
            0.5f * static_cast<float>(2 * zoom - 1) / static_cast<float>(2 * zoom);
        const auto [lo, hi] = std::minmax_element(flat.values.begin(), flat.values.end());
        CHECK(*lo == Approx(expected).margin(1e-6));
        CHECK(*hi == Approx(expected).margin(1e-6));
    }
}

TEST_CASE("turbulence: the sum of the smooth levels", "[noise]") {
    const NoiseVolume r = water::randomVolume(NoiseSize{32, 16, 64}, 5);
    const int zoom = 16;
    std::vector<double> sum(r.values.size(), 0.0);
    for (int s = zoom; s >= 1; s /= 2) {
        const NoiseVolume level = water::smoothVolume(r, s);
        for (std::size_t i = 0; i < sum.size(); ++i) {
            sum[i] += static_cast<double>(level.values[i]) * s;
        }
    }
    const NoiseVolume t = lessonTurbulence(r, zoom);
    double worst = 0.0;
    for (std::size_t i = 0; i < sum.size(); ++i) {
        worst = std::max(worst, std::abs(sum[i] / (2.0 * zoom) - static_cast<double>(t.values[i])));
    }
    CHECK(worst <= 1e-5);
}

TEST_CASE("turbulence: the lesson equals the literal reference", "[noise]") {
    const std::vector<NoiseSize> sizes{
        {16, 16, 16}, {16, 32, 64}, {64, 16, 32}, {32, 64, 16}, {64, 64, 64}};
    for (const NoiseSize& size : sizes) {
        for (std::uint32_t seed : {42u, 7u, 123456789u}) {
            const NoiseVolume r = water::randomVolume(size, seed);
            for (int zoom : {1, 2, 8, 16}) {
                CAPTURE(size.width, size.height, size.depth, seed, zoom);
                const NoiseVolume lesson = lessonTurbulence(r, zoom);
                const NoiseVolume ref = water::reference::turbulenceVolume(r, zoom);
                CHECK(maxAbsDifference(lesson, ref) <= 1e-6f);
            }
        }
    }
}

namespace {

// Largest |difference| between neighbours along `axis` inside the volume.
float maxInteriorStep(const NoiseVolume& t, int axis) {
    const int n = axisSize(t, axis);
    const int nu = axisSize(t, axis == 0 ? 1 : 0);
    const int nw = axisSize(t, axis == 2 ? 1 : 2);
    float worst = 0.0f;
    for (int w = 0; w < nw; ++w) {
        for (int u = 0; u < nu; ++u) {
            for (int c = 0; c + 1 < n; ++c) {
                worst = std::max(worst, std::abs(sampleOnAxis(t, axis, c + 1, u, w) -
                                                 sampleOnAxis(t, axis, c, u, w)));
            }
        }
    }
    return worst;
}

// Largest |difference| across one face when the volume is tiled: face "low"
// (side 0, coordinate 0) meets the previous tile's last layer; face "high"
// (side 1, coordinate n-1) meets the next tile's first layer.
float maxSeamStep(const NoiseVolume& t, int axis, int side) {
    const int n = axisSize(t, axis);
    const int nu = axisSize(t, axis == 0 ? 1 : 0);
    const int nw = axisSize(t, axis == 2 ? 1 : 2);
    const int face = side == 0 ? 0 : n - 1;
    const int across = side == 0 ? n - 1 : 0;
    float worst = 0.0f;
    for (int w = 0; w < nw; ++w) {
        for (int u = 0; u < nu; ++u) {
            worst = std::max(worst, std::abs(sampleOnAxis(t, axis, face, u, w) -
                                             sampleOnAxis(t, axis, across, u, w)));
        }
    }
    return worst;
}

}  // namespace

TEST_CASE("turbulence: tiles seamlessly across every face", "[noise]") {
    // Across a face the field continues exactly as it does between two interior
    // layers at a cell boundary, so the seam steps are a sample of the same
    // distribution as the interior steps (a smaller one, so their maximum is
    // normally a bit smaller). The slack of 10% only absorbs that sampling; a
    // real seam is several times larger (see the ramp below).
    struct Case {
        NoiseSize size;
        int zoom;
    };
    for (const Case& cs : {Case{{32, 16, 64}, 8}, Case{{64, 64, 64}, 16}, Case{{16, 32, 16}, 4}}) {
        const NoiseVolume t = lessonTurbulence(water::randomVolume(cs.size, 42), cs.zoom);
        for (int axis = 0; axis < 3; ++axis) {
            const float interior = maxInteriorStep(t, axis);
            for (int side = 0; side < 2; ++side) {
                const float seam = maxSeamStep(t, axis, side);
                CAPTURE(cs.size.width, cs.size.height, cs.size.depth, cs.zoom, axis, side, seam,
                        interior);
                CHECK(interior > 0.0f);
                CHECK(seam <= interior * 1.1f + 1e-6f);
            }
        }
    }

    // Control: a ramp along x does not tile, and the check sees it.
    NoiseVolume ramp = filledVolume(16, 16, 16, 0.0f);
    for (int z = 0; z < 16; ++z) {
        for (int y = 0; y < 16; ++y) {
            for (int x = 0; x < 16; ++x) {
                ramp.at(x, y, z) = static_cast<float>(x) / 16.0f;
            }
        }
    }
    CHECK(maxSeamStep(ramp, 0, 0) > maxInteriorStep(ramp, 0) * 1.1f + 1e-6f);
}

TEST_CASE("noise: invalid sizes and zooms throw", "[noise]") {
    using Catch::Matchers::Contains;
    for (int bad : {0, -16, 8, 15, 24, 100, 512}) {
        CAPTURE(bad);
        CHECK_THROWS_AS(water::randomVolume(NoiseSize{bad, 16, 16}), std::invalid_argument);
        CHECK_THROWS_AS(water::randomVolume(NoiseSize{16, bad, 16}), std::invalid_argument);
        CHECK_THROWS_AS(water::randomVolume(NoiseSize{16, 16, bad}), std::invalid_argument);
    }
    CHECK_THROWS_WITH(water::randomVolume(NoiseSize{100, 16, 16}),
                      Contains("width 100") && Contains("power of two"));
    CHECK_THROWS_WITH(water::randomVolume(NoiseSize{16, 16, 512}), Contains("depth 512"));

    const NoiseVolume r = water::randomVolume(NoiseSize{16, 32, 64}, 1);
    for (int zoom : {0, -2, 3, 12, 32, 64}) {
        CAPTURE(zoom);
        CHECK_THROWS_AS(water::blockVolume(r, zoom), std::invalid_argument);
        CHECK_THROWS_AS(water::smoothVolume(r, zoom), std::invalid_argument);
        CHECK_THROWS_AS(water::turbulenceSlice(r, zoom, 0), std::invalid_argument);
    }
    CHECK_THROWS_WITH(water::turbulenceSlice(r, 32, 0), Contains("zoom 32") && Contains("16"));
    CHECK_NOTHROW(water::turbulenceSlice(r, 16, 63));
    CHECK_THROWS_WITH(water::turbulenceSlice(r, 16, 64), Contains("slice 64"));

    NoiseVolume broken = r;
    broken.values.pop_back();
    CHECK_THROWS_WITH(water::turbulenceSlice(broken, 4, 0), Contains("expected 32768"));
    NoiseVolume empty;
    CHECK_THROWS_AS(water::smoothVolume(empty, 1), std::invalid_argument);
}

TEST_CASE("stage slices equal the slices of the stage volumes", "[noise]") {
    const NoiseVolume r = water::randomVolume(NoiseSize{16, 32, 16}, 11);
    const NoiseVolume block = water::blockVolume(r, 4);
    const NoiseVolume smooth = water::smoothVolume(r, 8);
    for (int z : {0, 5, 15}) {
        const std::vector<float> b = water::blockSlice(r, 4, z);
        const std::vector<float> s = water::smoothSlice(r, 8, z);
        REQUIRE(b.size() == 16u * 32u);
        for (int y = 0; y < 32; ++y) {
            for (int x = 0; x < 16; ++x) {
                const auto i = static_cast<std::size_t>(x + 16 * y);
                CHECK(b[i] == block.at(x, y, z));
                CHECK(s[i] == smooth.at(x, y, z));
            }
        }
    }
    CHECK_THROWS_AS(water::blockSlice(r, 4, 16), std::invalid_argument);
    CHECK_THROWS_AS(water::smoothSlice(r, 8, -1), std::invalid_argument);
    CHECK_THROWS_AS(water::smoothSlice(r, 3, 0), std::invalid_argument);
}
