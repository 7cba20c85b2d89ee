// The noise volume as a 3D texture on the real driver: the texels are the volume's values as
// half floats, slice for slice; a shader samples them within 2^-12 of the floats; the texture
// repeats on every axis like the volume; a NoiseTexture rebuilds in place.
#include "chapters/03_noise/fast_noise.hpp"
#include "chapters/03_noise/noise_texture.hpp"
#include "gl_context.hpp"

#include <catch2/catch.hpp>

#include <cstdint>
#include <vector>

using namespace water;

namespace {

// The whole texture as the driver holds it, read back as halves (no conversion on the way).
std::vector<std::uint16_t> readHalves(const Texture& texture, NoiseSize size) {
    std::vector<std::uint16_t> halves(static_cast<std::size_t>(size.width) *
                                      static_cast<std::size_t>(size.height) *
                                      static_cast<std::size_t>(size.depth));
    glBindTexture(GL_TEXTURE_3D, texture.id());
    glPixelStorei(GL_PACK_ALIGNMENT, 2);
    glGetTexImage(GL_TEXTURE_3D, 0, GL_RED, GL_HALF_FLOAT, halves.data());
    REQUIRE(glGetError() == GL_NO_ERROR);
    return halves;
}

// How many texels differ from halfFromFloat of the volume's value.
std::size_t mismatches(const std::vector<std::uint16_t>& halves, const NoiseVolume& volume) {
    REQUIRE(halves.size() == volume.values.size());
    std::size_t wrong = 0;
    for (std::size_t i = 0; i < halves.size(); ++i) {
        if (halves[i] != halfFromFloat(volume.values[i])) {
            ++wrong;
        }
    }
    return wrong;
}

}  // namespace

TEST_CASE("the 3D noise texture holds the volume's values as halves and wraps", "[gl][noise]") {
    test::requireGlContext();
    const NoiseVolume volume = turbulenceVolume(NoiseSize{16, 32, 64}, 9, 8);
    const Texture texture = makeNoiseTexture(volume);

    // Texel centres, and the same texels one whole volume further along each axis.
    std::vector<glm::vec4> coordinates;
    std::vector<float> expected;
    for (int i = 0; i < 300; ++i) {
        const int x = (i * 7) % volume.width;
        const int y = (i * 13) % volume.height;
        const int z = (i * 29) % volume.depth;
        const glm::vec3 centre((static_cast<float>(x) + 0.5f) / static_cast<float>(volume.width),
                               (static_cast<float>(y) + 0.5f) / static_cast<float>(volume.height),
                               (static_cast<float>(z) + 0.5f) / static_cast<float>(volume.depth));
        const glm::vec3 shift(static_cast<float>(i % 3 == 0), static_cast<float>(i % 3 == 1),
                              -static_cast<float>(i % 3 == 2));
        coordinates.emplace_back(centre + shift, 0.0f);
        expected.push_back(volume.at(x, y, z));
    }
    const auto gpu = test::evaluateGlsl(
        "02_reflection_refraction/water.glsl", "result = vec4(texture(noiseVolume, in0.xyz).r);",
        {coordinates}, "uniform sampler3D noiseVolume;", [&](const Program& program, int unit) {
            texture.bind(unit);
            program.set("noiseVolume", unit);
        });
    for (std::size_t i = 0; i < gpu.size(); ++i) {
        INFO("sample " << i);
        // At a texel centre the filter returns that texel: the half, exactly.
        CHECK(gpu[i].x == Approx(floatFromHalf(halfFromFloat(expected[i]))).margin(1e-7));
        CHECK(gpu[i].x == Approx(expected[i]).margin(0x1p-12));
    }
}

TEST_CASE("between texels the texture filters linearly", "[gl][noise]") {
    test::requireGlContext();
    const NoiseVolume volume = turbulenceVolume(NoiseSize{16, 16, 16}, 3, 4);
    const Texture texture = makeNoiseTexture(volume);
    // Halfway between texel centres x = 2 and x = 3 (y, z at centres 5 and 7): the mean.
    const glm::vec4 at(3.0f / 16.0f, 5.5f / 16.0f, 7.5f / 16.0f, 0.0f);
    const auto gpu = test::evaluateGlsl(
        "02_reflection_refraction/water.glsl", "result = vec4(texture(noiseVolume, in0.xyz).r);",
        {{at}}, "uniform sampler3D noiseVolume;", [&](const Program& program, int unit) {
            texture.bind(unit);
            program.set("noiseVolume", unit);
        });
    CHECK(gpu[0].x == Approx(0.5f * (volume.at(2, 5, 7) + volume.at(3, 5, 7))).margin(1e-3));
}

TEST_CASE("the texture's halves are the volume's, slice for slice", "[gl][noise]") {
    test::requireGlContext();
    // 256 x 128 slices go up in slabs of 4: sixteen slabs, each at its own depth.
    const NoiseSize size{256, 128, 64};
    const NoiseVolume volume = turbulenceVolume(size, 11, 16);
    const Texture texture = makeNoiseTexture(volume);
    CHECK(mismatches(readHalves(texture, size), volume) == 0);
}

TEST_CASE("NoiseTexture: the turbulence straight from a lattice, rebuilt in place", "[gl][noise]") {
    test::requireGlContext();
    const NoiseSize size{256, 128, 32};
    NoiseTexture noise;
    const GLuint id = noise.texture().id();

    noise.build(RandomLattice(size, 1), 8);
    CHECK(noise.size().width == 256);
    CHECK(noise.size().depth == 32);
    CHECK(mismatches(readHalves(noise.texture(), size),
                     turbulenceVolume(randomVolume(size, 1), 8)) == 0);

    // Another seed, the same size: the same texture, new values.
    noise.build(RandomLattice(size, 2), 8);
    CHECK(noise.texture().id() == id);
    CHECK(mismatches(readHalves(noise.texture(), size),
                     turbulenceVolume(randomVolume(size, 2), 8)) == 0);

    // Another size: new storage of that size.
    const NoiseSize small{16, 32, 64};
    noise.build(RandomLattice(small, 2), 4);
    CHECK(noise.size().height == 32);
    CHECK(mismatches(readHalves(noise.texture(), small),
                     turbulenceVolume(randomVolume(small, 2), 4)) == 0);

    // A finishing step changes every slice before it goes up: here each slice becomes z/64.
    noise.build(RandomLattice(small, 2), 4, [](int z, float* slice) {
        std::fill(slice, slice + 16 * 32, static_cast<float>(z) / 64.0f);
    });
    const std::vector<std::uint16_t> halves = readHalves(noise.texture(), small);
    CHECK(halves[0] == halfFromFloat(0.0f));
    CHECK(halves[16 * 32 * 40 + 5] == halfFromFloat(40.0f / 64.0f));
    CHECK(halves.back() == halfFromFloat(63.0f / 64.0f));

    // A stored volume goes into the same texture too.
    const NoiseVolume stored = turbulenceVolume(small, 5, 2);
    noise.upload(stored);
    CHECK(mismatches(readHalves(noise.texture(), small), stored) == 0);

    CHECK_THROWS_AS(noise.build(RandomLattice(small, 2), 3), std::invalid_argument);
    CHECK(glGetError() == GL_NO_ERROR);
}
