// Chapter 07's floating objects read the water's height on the CPU
// (chapters/07_animated_water/height_windows.hpp) from the same texture the GPU draws: the height
// there, rendered on the driver into a float target, must be the CPU's (tolerance: the
// filter-weight precision a GPU may use).
#include "chapters/03_noise/noise.hpp"
#include "chapters/03_noise/noise_texture.hpp"
#include "chapters/04_sine_waves/waves.hpp"
#include "chapters/07_animated_water/height_windows.hpp"
#include "gl_context.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

using namespace water;

TEST_CASE("floating: the CPU's windows see the heights the GPU's texture holds", "[gl][floating]") {
    test::requireGlContext();
    // The chapters' pipeline at 32^3: the lattice's turbulence streamed into the texture, mixed
    // with the course paper's waves on the way, and the windows around two objects kept on the CPU.
    const NoiseSize size{32, 32, 32};
    const RandomLattice lattice(size, 42);
    const WaveSliceMixer mixer(size, paperWaves(), WaveVolumeParams{8.0f, 2.0f, 0.75f});
    const std::vector<glm::vec2> centres = {{-2.5f, 2.4f}, {3.7f, -3.8f}};  // one at the edge
    // noise.tiles: the volume once across the pool, or twice (the window lies elsewhere in it).
    const float tiles = GENERATE(1.0f, 2.0f);
    std::vector<TexelRect> rects;
    for (glm::vec2 c : centres) {
        rects.push_back(windowAround(size, 8.0f, tiles, {c, 1.0f}));
    }
    HeightWindows windows(size, rects);
    NoiseTexture texture;
    float lowest = 1.0f;
    float highest = 0.0f;
    texture.build(lattice, 8, [&](int z, float* slice) {
        mixer.mix(z, slice);
        windows.take(z, slice);
    });

    // Points under the objects' hulls (within 0.9 m of their centres), at many times.
    std::vector<glm::vec4> points;
    for (int n = 0; n < 300; ++n) {
        const glm::vec2 c = centres[static_cast<std::size_t>(n % 2)];
        const float a = 0.37f * static_cast<float>(n);
        const float r = 0.9f * std::fmod(0.618f * static_cast<float>(n), 1.0f);
        const float x = c.x + r * std::cos(a);
        const float z = c.y + r * std::sin(a);
        const float t = 0.05f * static_cast<float>(n);
        // WaveField::textureCoordinate, as the shaders compute it.
        points.emplace_back((x / 8.0f + 0.5f) * tiles, (z / 8.0f + 0.5f) * tiles,
                            waveVolumeSliceCoordinate(t, 32), 0.0f);
    }
    const std::vector<glm::vec4> gpu = test::evaluateGlsl(
        "04_sine_waves/waves.glsl", "result = vec4(texture(heights, in0.xyz).r);", {points},
        "uniform sampler3D heights;\n", [&](const Program& program, int unit) {
            texture.bind(unit);
            program.set("heights", unit);
        });
    float worst = 0.0f;
    for (std::size_t i = 0; i < points.size(); ++i) {
        const float cpu = windows.sample(glm::vec3(points[i]));
        lowest = std::min(lowest, cpu);
        highest = std::max(highest, cpu);
        worst = std::max(worst, std::abs(gpu[i].x - cpu));
    }
    // The same half-float texels, filtered: only the weights' precision may differ (2^-9 on
    // each of three axes, times a neighbour difference below 0.2 here); llvmpipe filters with
    // float weights.
    INFO("tiles " << tiles << ": largest difference " << worst << " over values " << lowest
                  << " .. " << highest);
    CHECK(highest - lowest > 0.2f);  // the points see waves, not a constant
    CHECK(worst <= 3.0f * 0.2f / 512.0f);
}
