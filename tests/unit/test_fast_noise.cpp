// Tests of the fast path (chapters/03_noise/fast_noise.hpp): its values equal the lesson's
// (chapters/03_noise/noise.hpp) and the literal reference (tests/noise_reference.hpp), bit for
// bit where they are the same arithmetic; its pieces (the Mersenne Twister in blocks, the lattice
// kept as generator states, the turbulence slice by slice, the threads and the slabs) each do
// what the lesson would.
#include <catch2/catch.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <stdexcept>
#include <thread>
#include <vector>

#include "chapters/03_noise/fast_noise.hpp"
#include "chapters/03_noise/half_float.hpp"
#include "tests/noise_reference.hpp"
#include "tests/noise_volume_helpers.hpp"

using water::NoiseSize;
using water::NoiseVolume;
using water::testing::filledVolume;
using water::testing::maxAbsDifference;
using water::testing::unitFromRaw;

namespace {

// The lesson's stage 4 (noise.cpp) as a whole volume.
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

TEST_CASE("turbulence: fast generator equals the literal reference", "[noise]") {
    // And the lesson: the same sums in another order, so equal to float rounding.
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
                CHECK(maxAbsDifference(fast, lessonTurbulence(r, zoom)) <= 1e-6f);
            }
        }
    }
}

TEST_CASE("turbulence: the default 256^3, zoom 32, seed 42, sampled", "[noise]") {
    const NoiseVolume r = water::randomVolume(NoiseSize{}, water::kDefaultNoiseSeed);
    const NoiseVolume fast = water::turbulenceVolume(r, water::kDefaultNoiseZoom);
    CHECK(fast.values == water::turbulenceVolume(NoiseSize{}).values);  // the convenience form
    // Whole slices against the lesson: the first two, where z wraps, and the last.
    for (int z : {0, 1, 255}) {
        const std::vector<float> lesson = water::turbulenceSlice(r, 32, z);
        float worstSlice = 0.0f;
        for (std::size_t i = 0; i < lesson.size(); ++i) {
            const float value = fast.values[lesson.size() * static_cast<std::size_t>(z) + i];
            worstSlice = std::max(worstSlice, std::abs(lesson[i] - value));
        }
        CHECK(worstSlice <= 1e-6f);
    }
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

TEST_CASE("RandomLattice: draws the random volume's slices and parts of them", "[noise]") {
    const NoiseSize size{32, 16, 64};
    const NoiseVolume r = water::randomVolume(size, 5);
    const water::RandomLattice lattice(size, 5);
    CHECK(lattice.size().width == 32);
    CHECK(lattice.size().depth == 64);
    CHECK(lattice.seed() == 5u);
    bool slices = true, corners = true;
    std::vector<float> corner(8 * 4);
    for (int z = 0; z < size.depth; ++z) {
        const std::vector<float> slice = lattice.slice(z);
        REQUIRE(slice.size() == 32u * 16u);
        lattice.draw(z, 8, 4, corner.data());  // the corner a level of zoom 4 reads
        for (int y = 0; y < size.height; ++y) {
            for (int x = 0; x < size.width; ++x) {
                slices = slices && slice[static_cast<std::size_t>(x + 32 * y)] == r.at(x, y, z);
                if (x < 8 && y < 4) {
                    corners =
                        corners && corner[static_cast<std::size_t>(x + 8 * y)] == r.at(x, y, z);
                }
            }
        }
    }
    CHECK(slices);
    CHECK(corners);
    // Rows of a slice: the first rows only, nothing written past them.
    std::vector<float> rows(32 * 3 + 1, -1.0f);
    lattice.draw(17, 32, 3, rows.data());
    CHECK(rows[0] == r.at(0, 0, 17));
    CHECK(rows[32 * 3 - 1] == r.at(31, 2, 17));
    CHECK(rows[32 * 3] == -1.0f);

    CHECK_THROWS_AS(lattice.slice(64), std::invalid_argument);
    CHECK_THROWS_AS(lattice.draw(-1, 32, 1, rows.data()), std::invalid_argument);
    CHECK_THROWS_AS(lattice.draw(0, 32, 17, rows.data()), std::invalid_argument);
    CHECK_THROWS_AS(lattice.draw(0, 33, 1, rows.data()), std::invalid_argument);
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

            // Slice by slice with one workspace, whatever planes it holds from the slices before:
            // in order, backwards, and in steps of 3, 5 and 7.
            const water::TurbulenceSlices slices(lattice, zoom);
            CHECK(slices.zoom() == zoom);
            auto workspace = slices.workspace();
            std::vector<float> slice(static_cast<std::size_t>(size.width * size.height));
            bool same = true;
            std::vector<int> order;
            for (int z = 0; z < size.depth; ++z) {
                order.push_back(z);
            }
            for (int z = size.depth - 1; z >= 0; --z) {
                order.push_back(z);
            }
            for (int step : {3, 5, 7}) {
                for (int z = 0; z < size.depth * step; z += step) {
                    order.push_back(z % size.depth);
                }
            }
            for (const int z : order) {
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

TEST_CASE("streamHalfSlabs: every slice once, in slabs, handed on in order on the calling thread",
          "[noise]") {
    // 256 x 128 slices are 64 KiB of halves: 4 to a slab of 256 KiB, 16 slabs for depth 64.
    const NoiseSize size{256, 128, 64};
    const std::size_t sliceFloats = 256u * 128u;
    for (int threads : {1, 2, 5}) {
        CAPTURE(threads);
        std::vector<int> seen(64, 0);
        std::vector<int> slabStarts;
        bool onCaller = true, valuesRight = true;
        const std::thread::id caller = std::this_thread::get_id();
        water::streamHalfSlabs(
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
                slabStarts.push_back(z0);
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
        std::vector<int> expected;
        for (int z0 = 0; z0 < 64; z0 += 4) {
            expected.push_back(z0);
        }
        CHECK(slabStarts == expected);
        CHECK(std::all_of(seen.begin(), seen.end(), [](int n) { return n == 1; }));
    }
}

TEST_CASE("streamHalfSlabs: at most threads + 1 slabs exist at once", "[noise]") {
    // A slow consumer lets the makers run ahead as far as they may: a slab (4 slices here) is
    // started only once the slab `threads + 1` places before it has been handed on.
    const NoiseSize size{256, 128, 64};
    for (int threads : {1, 2, 3}) {
        CAPTURE(threads);
        std::atomic<int> handedOn{0};
        std::atomic<bool> withinBound{true};
        water::streamHalfSlabs(
            size,
            [&](int z, int, float* scratch) {
                if (z / 4 >= handedOn + threads + 1) {
                    withinBound = false;
                }
                std::fill(scratch, scratch + 256 * 128, 0.5f);
                return static_cast<const float*>(scratch);
            },
            [&](int, int, const std::uint16_t*) {
                std::this_thread::sleep_for(std::chrono::milliseconds(2));
                ++handedOn;
            },
            threads);
        CHECK(withinBound);
        CHECK(handedOn == 16);
    }
}

TEST_CASE("streamHalfSlabs: values outside the normal halves convert correctly too", "[noise]") {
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
    water::streamHalfSlabs(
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

TEST_CASE("streamHalfSlabs: an exception in a maker or the consumer reaches the caller",
          "[noise]") {
    const NoiseSize size{16, 16, 64};
    auto fine = [](int, int, float* scratch) {
        std::fill(scratch, scratch + 256, 0.5f);
        return static_cast<const float*>(scratch);
    };
    auto ignore = [](int, int, const std::uint16_t*) {};
    CHECK_THROWS_WITH(water::streamHalfSlabs(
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
        water::streamHalfSlabs(
            size, fine,
            [](int, int, const std::uint16_t*) { throw std::runtime_error("upload failed"); }, 2),
        "upload failed");
}

TEST_CASE("streamTurbulenceHalves: the turbulence's halves, finished on request", "[noise]") {
    const NoiseSize size{256, 128, 32};  // eight slabs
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
