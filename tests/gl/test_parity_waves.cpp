// shaders/04_sine_waves/waves.glsl against chapters/04_sine_waves/waves.cpp and analyticWaveNormal
// (chapters/05_wave_normals/height_normals.cpp), on the real driver.
#include "chapters/04_sine_waves/waves.hpp"
#include "chapters/05_wave_normals/height_normals.hpp"
#include "gl_context.hpp"

#include <catch2/catch.hpp>
#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <string>

using namespace water;

namespace {

// The wave sets the GLSL is checked on: the presets, and one with a negative amplitude, a
// negative bias, an even power above 2 and a faster clock.
std::vector<std::vector<Wave>> waveSets() {
    std::vector<std::vector<Wave>> sets;
    for (const std::string& name : wavePresetNames()) {
        sets.push_back(wavePreset(name));
    }
    sets.push_back({Wave{-0.3f, 110.0f, 1.7f, 2.0f, 0.4f, -0.5f, 4},
                    Wave{0.2f, 200.0f, 0.6f, -1.0f, 2.0f, 1.5f, 1}});
    return sets;
}

void setWaves(const Program& program, const std::vector<Wave>& waves) {
    for (std::size_t i = 0; i < waves.size(); ++i) {
        const std::string w = "testWaves[" + std::to_string(i) + "].";
        program.set(w + "amplitude", waves[i].amplitude);
        program.set(w + "directionDegrees", waves[i].directionDegrees);
        program.set(w + "spatialFrequency", waves[i].spatialFrequency);
        program.set(w + "timeFrequency", waves[i].timeFrequency);
        program.set(w + "phase", waves[i].phase);
        program.set(w + "bias", waves[i].bias);
        program.set(w + "exponent", waves[i].exponent);
    }
    program.set("testWaveCount", static_cast<int>(waves.size()));
}

const char* kDeclarations = "uniform Wave testWaves[kMaxWaves];\nuniform int testWaveCount;\n";

// Points (x, z, t) across the pool (8 m, paper units up to +-6 with scale 1.5) and a loop of time.
std::vector<glm::vec4> samplePoints() {
    std::vector<glm::vec4> points;
    for (int i = 0; i < 16; ++i) {
        for (int j = 0; j < 16; ++j) {
            for (int k = 0; k < 4; ++k) {
                points.emplace_back(-4.0f + 0.53f * static_cast<float>(i),
                                    -4.0f + 0.51f * static_cast<float>(j),
                                    1.6f * static_cast<float>(k), 0.0f);
            }
        }
    }
    return points;
}

}  // namespace

TEST_CASE("GLSL wave phase, height and sum match C++", "[parity][waves]") {
    const std::vector<glm::vec4> points = samplePoints();
    const float scale = 1.5f;
    float worstSum = 0.0f, worstHeight = 0.0f;
    for (const std::vector<Wave>& waves : waveSets()) {
        const auto gpu =
            test::evaluateGlsl("04_sine_waves/waves.glsl",
                               "vec2 xz = 1.5 * in0.xy; float t = in0.z;\n"
                               "    result.x = waveSum(testWaves, testWaveCount, xz, t);\n"
                               "    result.y = waveHeight(testWaves[0], xz, t);\n"
                               "    result.z = wavePhase(testWaves[0], xz, t);",
                               {points}, kDeclarations,
                               [&](const Program& program, int) { setWaves(program, waves); });
        REQUIRE(gpu.size() == points.size());
        const WaveRange range = waveSumRange(waves);
        for (std::size_t i = 0; i < gpu.size(); ++i) {
            const float x = scale * points[i].x, z = scale * points[i].y, t = points[i].z;
            INFO("waves " << waves.size() << ", point " << x << ", " << z << ", t " << t);
            CHECK(gpu[i].z == Approx(wavePhase(waves[0], x, z, t)).margin(2e-5));
            worstSum = std::max(
                worstSum, std::abs(gpu[i].x - waveSum(waves, x, z, t)) / (range.max - range.min));
            worstHeight =
                std::max(worstHeight, std::abs(gpu[i].y - waveHeight(waves[0], x, z, t)) /
                                          (waveRange(waves[0]).max - waveRange(waves[0]).min));
        }
    }
    // Relative to each range. llvmpipe measured 1.3e-6 (sum) and 1.6e-6 (one wave); the
    // tolerance leaves room for GPUs, whose sin is less accurate away from [-pi, pi].
    INFO("largest difference / range: sum " << worstSum << ", one wave " << worstHeight);
    CHECK(worstSum < 5e-5f);
    CHECK(worstHeight < 5e-5f);
    // The sum ignores waves past the count.
    const auto two = test::evaluateGlsl(
        "04_sine_waves/waves.glsl", "result.x = waveSum(testWaves, 2, in0.xy, in0.z);",
        {{{0.3f, -1.0f, 2.0f, 0.0f}}}, kDeclarations,
        [&](const Program& program, int) { setWaves(program, paperWaves()); });
    const std::vector<Wave> seed = paperWaves();
    const std::vector<Wave> firstTwo(seed.begin(), seed.begin() + 2);
    CHECK(two[0].x == Approx(waveSum(firstTwo, 0.3f, -1.0f, 2.0f)).margin(1e-6));
}

TEST_CASE("GLSL analytic wave normal matches C++", "[parity][waves][normals]") {
    const std::vector<glm::vec4> points = samplePoints();
    const float heightScale = 0.4f, scale = 1.5f;
    float worst = 0.0f;
    for (const std::vector<Wave>& waves : waveSets()) {
        const auto gpu = test::evaluateGlsl(
            "04_sine_waves/waves.glsl",
            "result.xyz = analyticWaveNormal(testWaves, testWaveCount, in0.xy, in0.z, 0.4, 1.5);",
            {points}, kDeclarations,
            [&](const Program& program, int) { setWaves(program, waves); });
        for (std::size_t i = 0; i < gpu.size(); ++i) {
            const glm::vec3 cpu = analyticWaveNormal(waves, points[i].x, points[i].y, points[i].z,
                                                     heightScale, scale);
            worst = std::max(worst, glm::length(glm::vec3(gpu[i]) - cpu));
        }
    }
    // llvmpipe measured 4.5e-6 (for unit normals); the same room for GPUs as above.
    INFO("largest |GLSL - C++| " << worst);
    CHECK(worst < 5e-5f);
}
