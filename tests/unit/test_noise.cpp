// Tests of the noise volume (chapters/03_noise/noise.hpp) and its NRRD output
// (chapters/03_noise/nrrd.hpp), against values worked out by hand and against the literal
// reference in tests/noise_reference.hpp; and of the streamed form (RandomLattice,
// TurbulenceSlices, half floats, streamHalfSlices) against the stored one.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <map>
#include <random>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "chapters/03_noise/noise.hpp"
#include "chapters/03_noise/nrrd.hpp"
#include "tests/noise_reference.hpp"

namespace fs = std::filesystem;
using water::NoiseSize;
using water::NoiseVolume;

namespace {

NoiseVolume filledVolume(int w, int h, int d, float value) {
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
float unitFromRaw(std::uint32_t raw) {
    return static_cast<float>(raw >> 8) / 16777216.0f;
}

float maxAbsDifference(const NoiseVolume& a, const NoiseVolume& b) {
    REQUIRE(a.values.size() == b.values.size());
    float worst = 0.0f;
    for (std::size_t i = 0; i < a.values.size(); ++i) {
        worst = std::max(worst, std::abs(a.values[i] - b.values[i]));
    }
    return worst;
}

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

// A directory of its own under the system temp dir, removed at the end.
struct TempDir {
    fs::path path;
    TempDir() {
        std::random_device rd;
        path = fs::temp_directory_path() / ("water_noise_test_" + std::to_string(rd()));
        fs::create_directories(path);
    }
    ~TempDir() {
        std::error_code ec;
        fs::remove_all(path, ec);
    }
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;
};

std::string fileBytes(const fs::path& p) {
    std::string bytes(static_cast<std::size_t>(fs::file_size(p)), '\0');
    std::ifstream in(p, std::ios::binary);
    in.read(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    REQUIRE(in.gcount() == static_cast<std::streamsize>(bytes.size()));
    return bytes;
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

    const NoiseVolume a = water::turbulenceVolume(size, 7, 8);
    const NoiseVolume b = water::turbulenceVolume(size, 7, 8);
    const NoiseVolume c = water::turbulenceVolume(size, 8, 8);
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
    const NoiseVolume t = water::turbulenceVolume(r, 2);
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
        const NoiseVolume flat = water::turbulenceVolume(filledVolume(16, 32, 16, 0.5f), zoom);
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
    const NoiseVolume t = water::turbulenceVolume(r, zoom);
    double worst = 0.0;
    for (std::size_t i = 0; i < sum.size(); ++i) {
        worst = std::max(worst, std::abs(sum[i] / (2.0 * zoom) - static_cast<double>(t.values[i])));
    }
    CHECK(worst <= 1e-5);
}

TEST_CASE("turbulence: fast generator equals the literal reference", "[noise]") {
    const std::vector<NoiseSize> sizes{
        {16, 16, 16}, {16, 32, 64}, {64, 16, 32}, {32, 64, 16}, {64, 64, 64}};
    for (const NoiseSize& size : sizes) {
        for (std::uint32_t seed : {42u, 7u, 123456789u}) {
            const NoiseVolume r = water::randomVolume(size, seed);
            for (int zoom : {1, 2, 8, 16}) {
                CAPTURE(size.width, size.height, size.depth, seed, zoom);
                const NoiseVolume fast = water::turbulenceVolume(r, zoom);
                const NoiseVolume ref = water::reference::turbulenceVolume(r, zoom);
                CHECK(maxAbsDifference(fast, ref) <= 1e-5f);
            }
        }
    }
}

TEST_CASE("turbulence: the default 256^3, zoom 32, seed 42, sampled", "[noise]") {
    const NoiseVolume r = water::randomVolume(NoiseSize{}, water::kDefaultNoiseSeed);
    const NoiseVolume fast = water::turbulenceVolume(r, water::kDefaultNoiseZoom);
    CHECK(fast.values == water::turbulenceVolume(NoiseSize{}).values);  // the convenience form
    std::mt19937 pick(1);
    double worst = 0.0;
    for (int n = 0; n < 20000; ++n) {
        const int x = static_cast<int>(pick() % 256u);
        const int y = static_cast<int>(pick() % 256u);
        const int z = static_cast<int>(pick() % 256u);
        worst = std::max(worst, std::abs(water::reference::turbulenceAt(r, x, y, z, 32) -
                                         static_cast<double>(fast.at(x, y, z))));
    }
    // The eight corners and faces of the volume too, where the wraps are.
    for (int z : {0, 1, 254, 255}) {
        for (int y : {0, 1, 254, 255}) {
            for (int x = 0; x < 256; ++x) {
                worst = std::max(worst, std::abs(water::reference::turbulenceAt(r, x, y, z, 32) -
                                                 static_cast<double>(fast.at(x, y, z))));
            }
        }
    }
    CHECK(worst <= 1e-5);
}

TEST_CASE("turbulence: thread count does not change the result", "[noise]") {
    const NoiseVolume r = water::randomVolume(NoiseSize{32, 16, 64}, 9);
    const NoiseVolume one = water::turbulenceVolume(r, 8, 1);
    for (int threads : {2, 3, 7, 64, 1000}) {
        CAPTURE(threads);
        CHECK(water::turbulenceVolume(r, 8, threads).values == one.values);
    }
    // Filling into an existing volume (reused or of another size) is the same.
    NoiseVolume out = water::turbulenceVolume(r, 8);
    water::fillTurbulence(r, 8, out);
    CHECK(out.values == one.values);
    NoiseVolume other = filledVolume(16, 16, 16, 0.25f);
    water::fillTurbulence(r, 8, other, 2);
    CHECK(other.width == 32);
    CHECK(other.height == 16);
    CHECK(other.depth == 64);
    CHECK(other.values == one.values);
    CHECK_THROWS_AS(water::fillTurbulence(out, 8, out), std::invalid_argument);
}

TEST_CASE("turbulence: all values from 0 up to but not including 1", "[noise]") {
    for (int zoom : {1, 2, 8, 16}) {
        for (std::uint32_t seed : {1u, 42u}) {
            CAPTURE(zoom, seed);
            const NoiseVolume t = water::turbulenceVolume(NoiseSize{16, 32, 64}, seed, zoom);
            const auto [lo, hi] = std::minmax_element(t.values.begin(), t.values.end());
            CHECK(*lo >= 0.0f);
            CHECK(*hi < 1.0f);
        }
    }
    // The largest possible random value everywhere: still below 1.
    const float top = 16777215.0f / 16777216.0f;
    for (int zoom : {1, 16}) {
        const NoiseVolume t = water::turbulenceVolume(filledVolume(16, 16, 16, top), zoom);
        CHECK(*std::max_element(t.values.begin(), t.values.end()) < 1.0f);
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
        const NoiseVolume t = water::turbulenceVolume(cs.size, 42, cs.zoom);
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
        CHECK_THROWS_AS(water::turbulenceVolume(r, zoom), std::invalid_argument);
    }
    CHECK_THROWS_WITH(water::turbulenceVolume(r, 32), Contains("zoom 32") && Contains("16"));
    CHECK_THROWS_AS(water::turbulenceVolume(NoiseSize{16, 16, 16}, 42, 32), std::invalid_argument);
    CHECK_NOTHROW(water::turbulenceVolume(r, 16));

    NoiseVolume broken = r;
    broken.values.pop_back();
    CHECK_THROWS_WITH(water::turbulenceVolume(broken, 4), Contains("expected 32768"));
    NoiseVolume empty;
    CHECK_THROWS_AS(water::smoothVolume(empty, 1), std::invalid_argument);
}

TEST_CASE("nrrd: written exactly, read back", "[noise]") {
    TempDir dir;
    const NoiseVolume t = water::turbulenceVolume(NoiseSize{16, 32, 64}, 42, 8);
    const fs::path file = dir.path / "noise.nrrd";
    water::writeNrrd(file.string(), t, 42, 8);

    const std::string expectedHeader =
        "NRRD0004\n"
        "type: float\n"
        "dimension: 3\n"
        "sizes: 16 32 64\n"
        "encoding: raw\n"
        "endian: little\n"
        "noise.seed:=42\n"
        "noise.zoom:=8\n"
        "\n";
    const std::string bytes = fileBytes(file);
    REQUIRE(bytes.size() == expectedHeader.size() + 4 * t.values.size());
    CHECK(bytes.substr(0, expectedHeader.size()) == expectedHeader);

    // The first float, byte by byte, least significant first.
    std::uint32_t bits = 0;
    std::memcpy(&bits, &t.values[0], 4);
    for (std::size_t b = 0; b < 4; ++b) {
        CHECK(static_cast<unsigned char>(bytes[expectedHeader.size() + b]) ==
              ((bits >> (8 * b)) & 0xffu));
    }

    std::map<std::string, std::string> keys;
    const NoiseVolume back = water::readNrrd(file.string(), &keys);
    CHECK(back.width == 16);
    CHECK(back.height == 32);
    CHECK(back.depth == 64);
    CHECK(back.values == t.values);
    CHECK(keys == std::map<std::string, std::string>{{"noise.seed", "42"}, {"noise.zoom", "8"}});

    // Overwriting an existing file works and leaves only that file behind.
    const NoiseVolume t2 = water::turbulenceVolume(NoiseSize{16, 32, 64}, 43, 8);
    water::writeNrrd(file.string(), t2, 43, 8);
    CHECK(water::readNrrd(file.string()).values == t2.values);
    CHECK(std::distance(fs::directory_iterator(dir.path), fs::directory_iterator()) == 1);
}

TEST_CASE("nrrd: failures throw and leave no file", "[noise]") {
    using Catch::Matchers::Contains;
    TempDir dir;
    const NoiseVolume t = water::turbulenceVolume(NoiseSize{16, 16, 16}, 42, 4);

    // A directory that does not exist.
    const fs::path missing = dir.path / "no_such_dir" / "noise.nrrd";
    CHECK_THROWS_WITH(water::writeNrrd(missing.string(), t, 42, 4),
                      Contains(missing.string()) && Contains("No such file or directory"));
    CHECK_FALSE(fs::exists(missing));
    CHECK_FALSE(fs::exists(missing.parent_path()));

    // The target is a directory: the temporary file is made, the rename fails,
    // and the temporary file is removed again.
    const fs::path isDir = dir.path / "taken";
    fs::create_directories(isDir);
    CHECK_THROWS_AS(water::writeNrrd(isDir.string(), t, 42, 4), std::runtime_error);
    CHECK_THROWS_WITH(water::writeNrrd(isDir.string(), t, 42, 4), Contains(isDir.string()));
    CHECK(fs::is_directory(isDir));
    CHECK(std::distance(fs::directory_iterator(dir.path), fs::directory_iterator()) == 1);

    // A volume whose values do not match its size is refused.
    NoiseVolume broken = t;
    broken.values.pop_back();
    CHECK_THROWS_AS(water::writeNrrd((dir.path / "broken.nrrd").string(), broken, 42, 4),
                    std::invalid_argument);
    CHECK_FALSE(fs::exists(dir.path / "broken.nrrd"));
}

TEST_CASE("nrrd: reading rejects what it does not support", "[noise]") {
    using Catch::Matchers::Contains;
    TempDir dir;
    auto write = [&](const std::string& name, const std::string& content) {
        const fs::path p = dir.path / name;
        std::ofstream(p, std::ios::binary) << content;
        return p.string();
    };
    const std::string head =
        "NRRD0004\ntype: float\ndimension: 3\nsizes: 1 1 2\nencoding: raw\nendian: little\n\n";
    const std::string eightBytes(8, '\0');

    CHECK(water::readNrrd(write("ok.nrrd", head + eightBytes)).values ==
          std::vector<float>{0.0f, 0.0f});
    CHECK_THROWS_WITH(water::readNrrd((dir.path / "absent.nrrd").string()),
                      Contains("absent.nrrd") && Contains("No such file"));
    CHECK_THROWS_WITH(water::readNrrd(write("magic.nrrd", "P6\n1 1\n255\n\n")), Contains("magic"));
    CHECK_THROWS_WITH(water::readNrrd(write("short.nrrd", head + std::string(7, '\0'))),
                      Contains("bytes of data"));
    CHECK_THROWS_WITH(water::readNrrd(write("long.nrrd", head + std::string(12, '\0'))),
                      Contains("bytes of data"));
    std::string typeUchar = head;
    typeUchar.replace(typeUchar.find("float"), 5, "uchar");
    CHECK_THROWS_WITH(water::readNrrd(write("uchar.nrrd", typeUchar + eightBytes)),
                      Contains("uchar"));
    std::string gzip = head;
    gzip.replace(gzip.find("raw"), 3, "gzip");
    CHECK_THROWS_WITH(water::readNrrd(write("gzip.nrrd", gzip + eightBytes)), Contains("gzip"));
    std::string big = head;
    big.replace(big.find("little"), 6, "big");
    CHECK_THROWS_WITH(water::readNrrd(write("big.nrrd", big + eightBytes)), Contains("big"));
    CHECK_THROWS_WITH(water::readNrrd(write("nohead.nrrd", "NRRD0004\ntype: float\n")),
                      Contains("empty line"));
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

// ---- The streamed form -------------------------------------------------------------------

TEST_CASE("Mt19937Blocks: the std::mt19937 sequence, in pieces and with skips", "[noise]") {
    // Pieces of odd sizes and skips inside a block, to its end, across blocks and over
    // several whole blocks (624 outputs each).
    water::Mt19937Blocks blocks(42);
    std::mt19937 gen(42);
    const std::vector<std::size_t> pieces{1, 5, 618, 624, 1000, 3, 2500, 7};
    const std::vector<std::size_t> skips{0, 2, 623, 1, 1248, 625, 0, 5000};
    bool same = true;
    for (std::size_t i = 0; i < pieces.size(); ++i) {
        std::vector<float> got(pieces[i]);
        blocks.fillUnitFloats(got.data(), got.size());
        for (const float v : got) {
            same = same && v == unitFromRaw(static_cast<std::uint32_t>(gen()));
        }
        blocks.discard(skips[i]);
        gen.discard(skips[i]);
    }
    CHECK(same);
    // A copy is a saved position: it continues exactly where the original would.
    water::Mt19937Blocks saved = blocks;
    float a = 0.0f, b = 0.0f;
    blocks.fillUnitFloats(&a, 1);
    saved.fillUnitFloats(&b, 1);
    CHECK(a == b);
    CHECK(a == unitFromRaw(static_cast<std::uint32_t>(gen())));
}

TEST_CASE("RandomLattice: draws the random volume's slices and keeps its corner", "[noise]") {
    const NoiseSize size{32, 16, 64};
    const NoiseVolume r = water::randomVolume(size, 5);
    const water::RandomLattice lattice(size, 5);
    CHECK(lattice.size().width == 32);
    CHECK(lattice.size().depth == 64);
    CHECK(lattice.seed() == 5u);
    bool slices = true, corner = true;
    for (int z = 0; z < size.depth; ++z) {
        const std::vector<float> slice = lattice.slice(z);
        REQUIRE(slice.size() == 32u * 16u);
        for (int y = 0; y < size.height; ++y) {
            for (int x = 0; x < size.width; ++x) {
                slices = slices && slice[static_cast<std::size_t>(x + 32 * y)] == r.at(x, y, z);
                if (x < 16 && y < 8 && z < 32) {
                    corner = corner && lattice.corner(z)[x + 16 * y] == r.at(x, y, z);
                }
            }
        }
    }
    CHECK(slices);
    CHECK(corner);
    // Rows of a slice: the first rows only, nothing written past them.
    std::vector<float> rows(32 * 3 + 1, -1.0f);
    lattice.drawRows(17, 3, rows.data());
    CHECK(rows[0] == r.at(0, 0, 17));
    CHECK(rows[32 * 3 - 1] == r.at(31, 2, 17));
    CHECK(rows[32 * 3] == -1.0f);

    CHECK_THROWS_AS(lattice.slice(64), std::invalid_argument);
    CHECK_THROWS_AS(lattice.drawRows(-1, 1, rows.data()), std::invalid_argument);
    CHECK_THROWS_AS(lattice.drawRows(0, 17, rows.data()), std::invalid_argument);
    CHECK_THROWS_WITH(water::RandomLattice(NoiseSize{16, 24, 16}), Catch::Contains("height 24"));
}

TEST_CASE("RandomLattice: block and smooth slices equal the stored lattice's", "[noise]") {
    const NoiseSize size{32, 16, 64};
    const NoiseVolume r = water::randomVolume(size, 8);
    const water::RandomLattice lattice(size, 8);
    for (int zoom : {1, 2, 4, 16}) {
        for (int z : {0, 1, 5, 31, 63}) {
            CAPTURE(zoom, z);
            CHECK(water::blockSlice(lattice, zoom, z) == water::blockSlice(r, zoom, z));
            CHECK(water::smoothSlice(lattice, zoom, z) == water::smoothSlice(r, zoom, z));
        }
    }
    CHECK_THROWS_AS(water::blockSlice(lattice, 3, 0), std::invalid_argument);
    CHECK_THROWS_AS(water::smoothSlice(lattice, 4, 64), std::invalid_argument);
}

TEST_CASE("TurbulenceSlices: a RandomLattice gives the stored lattice's turbulence", "[noise]") {
    for (const NoiseSize size : {NoiseSize{32, 16, 64}, NoiseSize{16, 64, 32}}) {
        const NoiseVolume r = water::randomVolume(size, 42);
        const water::RandomLattice lattice(size, 42);
        for (int zoom : {1, 2, 8, 16}) {
            CAPTURE(size.width, size.height, size.depth, zoom);
            const NoiseVolume stored = water::turbulenceVolume(r, zoom);
            CHECK(maxAbsDifference(stored, water::reference::turbulenceVolume(r, zoom)) <= 1e-5f);

            NoiseVolume fromLattice;
            water::fillTurbulence(lattice, zoom, fromLattice, 2);
            CHECK(fromLattice.width == size.width);
            CHECK(fromLattice.values == stored.values);  // bit for bit

            // Slice by slice, in any order, with one workspace: still the same.
            const water::TurbulenceSlices slices(lattice, zoom);
            CHECK(slices.zoom() == zoom);
            auto workspace = slices.workspace();
            std::vector<float> slice(static_cast<std::size_t>(size.width * size.height));
            bool same = true;
            for (int z = size.depth - 1; z >= 0; z -= 3) {
                slices.compute(z, slice.data(), workspace);
                for (int y = 0; y < size.height; ++y) {
                    for (int x = 0; x < size.width; ++x) {
                        same = same && slice[static_cast<std::size_t>(x + size.width * y)] ==
                                           stored.at(x, y, z);
                    }
                }
            }
            CHECK(same);
        }
    }
    CHECK_THROWS_AS(water::TurbulenceSlices(water::RandomLattice(), 1), std::invalid_argument);
    CHECK_THROWS_AS(water::TurbulenceSlices(water::RandomLattice(NoiseSize{16, 16, 16}), 32),
                    std::invalid_argument);
}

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

TEST_CASE("streamHalfSlices: every slice once, in chunks, consumed on the calling thread",
          "[noise]") {
    // 256 x 128 slices are 64 KiB of halves: 16 to a chunk of 1 MiB, 4 chunks for depth 64.
    const NoiseSize size{256, 128, 64};
    const std::size_t sliceFloats = 256u * 128u;
    for (int threads : {1, 2, 5}) {
        CAPTURE(threads);
        std::vector<int> seen(64, 0);
        std::vector<int> chunkStarts;
        bool onCaller = true, valuesRight = true;
        const std::thread::id caller = std::this_thread::get_id();
        water::streamHalfSlices(
            size,
            [&](int z, int worker, float* scratch) {
                (void)worker;
                for (std::size_t i = 0; i < sliceFloats; ++i) {
                    scratch[i] = static_cast<float>(z) + static_cast<float>(i % 4) * 0.25f;
                }
                return static_cast<const float*>(scratch);
            },
            [&](int z0, int depth, const std::uint16_t* halves) {
                onCaller = onCaller && std::this_thread::get_id() == caller;
                chunkStarts.push_back(z0);
                for (int dz = 0; dz < depth; ++dz) {
                    ++seen[static_cast<std::size_t>(z0 + dz)];
                    for (std::size_t i = 0; i < sliceFloats; i += 97) {
                        const float expected =
                            static_cast<float>(z0 + dz) + static_cast<float>(i % 4) * 0.25f;
                        valuesRight =
                            valuesRight && halves[static_cast<std::size_t>(dz) * sliceFloats + i] ==
                                               water::halfFromFloat(expected);
                    }
                }
            },
            threads);
        CHECK(onCaller);
        CHECK(valuesRight);
        CHECK(chunkStarts == std::vector<int>{0, 16, 32, 48});
        CHECK(std::all_of(seen.begin(), seen.end(), [](int n) { return n == 1; }));
    }
}

TEST_CASE("streamHalfSlices: values outside the normal halves convert correctly too", "[noise]") {
    // One such value sends the whole slice down the slow path; the others must not suffer.
    const NoiseSize size{16, 16, 16};
    const std::vector<float> specials{0.0f,
                                      -0.0f,
                                      1e-6f,
                                      0x1p-25f,
                                      3.0f * 0x1p-25f,
                                      65520.0f,
                                      -1e10f,
                                      std::numeric_limits<float>::quiet_NaN()};
    std::vector<std::uint16_t> got(16 * 16 * 16);
    water::streamHalfSlices(
        size,
        [&](int z, int, float* scratch) {
            for (std::size_t i = 0; i < 256; ++i) {
                scratch[i] = z == 3 && i < specials.size() ? specials[i]
                                                           : 0.5f + static_cast<float>(i) / 512.0f;
            }
            return static_cast<const float*>(scratch);
        },
        [&](int z0, int depth, const std::uint16_t* halves) {
            std::copy(halves, halves + depth * 256, got.begin() + z0 * 256);
        },
        2);
    for (std::size_t i = 0; i < specials.size(); ++i) {
        CAPTURE(i);
        CHECK(got[3 * 256 + i] == water::halfFromFloat(specials[i]));
    }
    CHECK(got[3 * 256 + 8] == water::halfFromFloat(0.5f + 8.0f / 512.0f));
    CHECK(got[4 * 256 + 1] == water::halfFromFloat(0.5f + 1.0f / 512.0f));
}

TEST_CASE("streamHalfSlices: an exception in a producer or the consumer reaches the caller",
          "[noise]") {
    const NoiseSize size{16, 16, 64};
    auto fine = [](int, int, float* scratch) {
        std::fill(scratch, scratch + 256, 0.5f);
        return static_cast<const float*>(scratch);
    };
    auto ignore = [](int, int, const std::uint16_t*) {};
    CHECK_THROWS_WITH(water::streamHalfSlices(
                          size,
                          [&](int z, int w, float* scratch) {
                              if (z == 37) {
                                  throw std::runtime_error("slice 37 failed");
                              }
                              return fine(z, w, scratch);
                          },
                          ignore, 2),
                      "slice 37 failed");
    CHECK_THROWS_WITH(
        water::streamHalfSlices(
            size, fine,
            [](int, int, const std::uint16_t*) { throw std::runtime_error("upload failed"); }, 2),
        "upload failed");
}

TEST_CASE("streamTurbulenceHalves: the turbulence's halves, finished on request", "[noise]") {
    const NoiseSize size{256, 128, 32};  // two chunks
    const water::RandomLattice lattice(size, 3);
    const NoiseVolume stored = water::turbulenceVolume(water::randomVolume(size, 3), 8);
    const std::size_t sliceFloats = 256u * 128u;
    std::vector<std::uint16_t> got(stored.values.size());
    auto keep = [&](int z0, int depth, const std::uint16_t* halves) {
        std::copy(
            halves, halves + static_cast<std::size_t>(depth) * sliceFloats,
            got.begin() + static_cast<std::ptrdiff_t>(static_cast<std::size_t>(z0) * sliceFloats));
    };
    water::streamTurbulenceHalves(water::TurbulenceSlices(lattice, 8), keep);
    bool same = true;
    for (std::size_t i = 0; i < got.size(); ++i) {
        same = same && got[i] == water::halfFromFloat(stored.values[i]);
    }
    CHECK(same);

    // A finishing step sees each slice's floats before they become halves.
    water::streamTurbulenceHalves(
        water::TurbulenceSlices(lattice, 8), keep,
        [&](int z, float* slice) {
            for (std::size_t i = 0; i < sliceFloats; ++i) {
                slice[i] = 0.5f * slice[i] + static_cast<float>(z) / 64.0f;
            }
        },
        3);
    same = true;
    for (std::size_t i = 0; i < got.size(); i += 13) {
        const float z = static_cast<float>(i / sliceFloats);
        same = same && got[i] == water::halfFromFloat(0.5f * stored.values[i] + z / 64.0f);
    }
    CHECK(same);
}

TEST_CASE("LargeArray: large ones start on a 2 MiB boundary, and move", "[noise]") {
    water::LargeArray<float> big(std::size_t{3} << 20);  // 12 MiB
    REQUIRE(big.size() == std::size_t{3} << 20);
    CHECK(reinterpret_cast<std::uintptr_t>(big.data()) % (std::size_t{2} << 20) == 0);
    big[big.size() - 1] = 7.0f;  // the last element is there
    water::LargeArray<std::uint16_t> small(10);
    small[9] = 3;
    CHECK(small[9] == 3);
    water::LargeArray<float> moved = std::move(big);
    CHECK(moved.size() == std::size_t{3} << 20);
    CHECK(moved[moved.size() - 1] == 7.0f);
    CHECK(water::LargeArray<float>().data() == nullptr);
}
