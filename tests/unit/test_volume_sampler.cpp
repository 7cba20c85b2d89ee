// The CPU twin of GL_LINEAR + GL_REPEAT sampling of a 3D texture
// (chapters/03_noise/volume_sampler.hpp) on a hand-made 4 x 3 x 2 volume: values at texel centres,
// halfway, trilinear, wrapping.
#include <catch2/catch.hpp>

#include "chapters/03_noise/volume_sampler.hpp"

using namespace water;

namespace {

// value(i, j, k) = i + 10 j + 100 k: linear inside the volume, so trilinear filtering between
// texel centres gives the same linear function of the texel-space position u = s*n - 0.5.
NoiseVolume handMadeVolume() {
    NoiseVolume v;
    v.width = 4;
    v.height = 3;
    v.depth = 2;
    v.values.resize(24);
    for (int k = 0; k < 2; ++k) {
        for (int j = 0; j < 3; ++j) {
            for (int i = 0; i < 4; ++i) {
                v.at(i, j, k) = static_cast<float>(i + 10 * j + 100 * k);
            }
        }
    }
    return v;
}

// Texture coordinate of texel-space position u on an axis of n texels.
float coord(float u, int n) {
    return (u + 0.5f) / static_cast<float>(n);
}

}  // namespace

TEST_CASE("at texel centres the sample is the texel's value", "[sampler]") {
    const NoiseVolume v = handMadeVolume();
    for (int k = 0; k < 2; ++k) {
        for (int j = 0; j < 3; ++j) {
            for (int i = 0; i < 4; ++i) {
                const glm::vec3 centre(coord(static_cast<float>(i), 4),
                                       coord(static_cast<float>(j), 3),
                                       coord(static_cast<float>(k), 2));
                // (i + 0.5)/3 is not exact in float: a weight of about 1e-8 remains.
                CHECK(sampleVolumeLinear(v, centre) == Approx(v.at(i, j, k)).margin(1e-4));
            }
        }
    }
}

TEST_CASE("between centres the sample interpolates linearly", "[sampler]") {
    const NoiseVolume v = handMadeVolume();
    // Halfway between x = 1 and x = 2 (s = 2/4): (1 + 2)/2, at y = 1, z = 0 centres: 11.5.
    CHECK(sampleVolumeLinear(v, {0.5f, coord(1, 3), coord(0, 2)}) == Approx(11.5f));
    // Trilinear inside: u = (1.25, 0.5, 0.75) gives 1.25 + 5 + 75 = 81.25.
    CHECK(sampleVolumeLinear(v, {coord(1.25f, 4), coord(0.5f, 3), coord(0.75f, 2)}) ==
          Approx(81.25f));
}

TEST_CASE("the edges wrap like GL_REPEAT", "[sampler]") {
    const NoiseVolume v = handMadeVolume();
    const float y1 = coord(1, 3), z0 = coord(0, 2);
    // s = 0 lies halfway between texel 3 and texel 0: (13 + 10)/2 at y = 1.
    CHECK(sampleVolumeLinear(v, {0.0f, y1, z0}) == Approx(11.5f));
    // A quarter of the way from texel 3 to texel 0 (u = 3.25): 0.75*13 + 0.25*10.
    CHECK(sampleVolumeLinear(v, {coord(3.25f, 4), y1, z0}) == Approx(12.25f));
    // s + 1 and s - 2 are s.
    CHECK(sampleVolumeLinear(v, {coord(1.25f, 4) + 1.0f, y1, z0}) == Approx(11.25f));
    CHECK(sampleVolumeLinear(v, {coord(1.25f, 4) - 2.0f, y1, z0}) == Approx(11.25f));
    // t = 0: halfway between row 2 and row 0 at x = 0: (20 + 0)/2.
    CHECK(sampleVolumeLinear(v, {coord(0, 4), 0.0f, z0}) == Approx(10.0f));
    // r = 0 with two slices: halfway between slice 1 and slice 0; r = 1 the same.
    CHECK(sampleVolumeLinear(v, {coord(0, 4), coord(0, 3), 0.0f}) == Approx(50.0f));
    CHECK(sampleVolumeLinear(v, {coord(0, 4), coord(0, 3), 1.0f}) == Approx(50.0f));
    // The corner (0, 0, 0): the mean over x in {3, 0}, y in {2, 0}, z in {1, 0} of
    // x + 10 y + 100 z = 1.5 + 10 + 50.
    CHECK(sampleVolumeLinear(v, {0.0f, 0.0f, 0.0f}) == Approx(61.5f));
}

TEST_CASE("a one-texel volume is constant everywhere", "[sampler]") {
    NoiseVolume one;
    one.width = one.height = one.depth = 1;
    one.values = {0.375f};
    for (float s : {-3.7f, 0.0f, 0.5f, 0.99f, 12.25f}) {
        CHECK(sampleVolumeLinear(one, {s, 0.3f, -s}) == 0.375f);
    }
}
