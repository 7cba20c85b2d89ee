// shaders/05_wave_normals/height_normals.glsl against chapters/05_wave_normals/height_normals.cpp
// and the CPU sampler chapters/03_noise/volume_sampler.cpp, on the same height volume on the real
// driver.
#include "chapters/03_noise/noise.hpp"
#include "chapters/03_noise/noise_texture.hpp"
#include "chapters/03_noise/volume_sampler.hpp"
#include "chapters/04_sine_waves/waves.hpp"
#include "chapters/05_wave_normals/height_normals.hpp"
#include "gl_context.hpp"

#include <catch2/catch.hpp>
#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

using namespace water;

namespace {

// The course paper's waves in turbulence, 32 x 32 x 16 (weight 0.5).
NoiseVolume heightVolume() {
    const NoiseVolume turbulence = turbulenceVolume(NoiseSize{32, 32, 16}, 42, 8);
    NoiseVolume volume;
    fillWaveVolume(turbulence, paperWaves(), WaveVolumeParams{8.0f, 1.0f, 0.5f}, volume);
    return volume;
}

// Points anywhere (not on texel centres), some outside the pool and outside [0, 1] in r.
std::vector<glm::vec4> poolPoints() {
    std::vector<glm::vec4> points;
    for (int i = 0; i < 24; ++i) {
        for (int j = 0; j < 24; ++j) {
            const float r = -0.3f + 0.137f * static_cast<float>((i + 3 * j) % 11);
            points.emplace_back(
                -4.6f + 0.4f * static_cast<float>(i) + 0.013f * static_cast<float>(j),
                -4.3f + 0.39f * static_cast<float>(j), r, 0.0f);
        }
    }
    return points;
}

const char* kDeclarations = "uniform sampler3D heights;\nuniform HeightVolume field;\n";

std::vector<glm::vec4> evaluate(const Texture& texture, const HeightVolume& field,
                                const std::string& body, const std::vector<glm::vec4>& points) {
    return test::evaluateGlsl("05_wave_normals/height_normals.glsl", body, {points}, kDeclarations,
                              [&](const Program& program, int unit) {
                                  texture.bind(unit);
                                  program.set("heights", unit);
                                  program.set("field.poolWidth", field.poolWidth);
                                  program.set("field.heightScale", field.heightScale);
                                  program.set("field.mean", field.mean);
                                  program.set("field.slice", field.slice);
                              });
}

// The largest difference between two neighbouring texels (wrapping), on any axis.
float largestNeighbourDifference(const NoiseVolume& v) {
    float d = 0.0f;
    for (int k = 0; k < v.depth; ++k) {
        for (int j = 0; j < v.height; ++j) {
            for (int i = 0; i < v.width; ++i) {
                const float here = v.at(i, j, k);
                d = std::max(d, std::abs(here - v.at((i + 1) % v.width, j, k)));
                d = std::max(d, std::abs(here - v.at(i, (j + 1) % v.height, k)));
                d = std::max(d, std::abs(here - v.at(i, j, (k + 1) % v.depth)));
            }
        }
    }
    return d;
}

// The tolerance of one filtered sample. The GL specification leaves the precision of the
// filter weights to the implementation; GPUs commonly use 8 fractional bits, so a weight may be
// off by 2^-9 on each of the three axes, which moves the sample by at most that times the
// difference between the two texels it blends. (llvmpipe here measured far less, about 6e-8:
// it filters float textures with float weights. A wrong texel mapping, e.g. a half-texel
// offset, moves samples by about half a neighbour difference and fails by far.)
float sampleTolerance(const NoiseVolume& v) {
    return 3.0f * largestNeighbourDifference(v) / 512.0f;
}

}  // namespace

TEST_CASE("sampleVolumeLinear matches GL_LINEAR + GL_REPEAT on the driver", "[parity][sampler]") {
    test::requireGlContext();
    const NoiseVolume volume = heightVolume();
    const Texture texture = makeNoiseTexture(volume);
    std::vector<glm::vec4> coordinates;
    for (int n = 0; n < 2000; ++n) {
        const float f = static_cast<float>(n);
        coordinates.emplace_back(std::fmod(f * 0.01731f, 3.0f) - 1.0f,
                                 std::fmod(f * 0.02377f, 2.5f) - 0.7f,
                                 std::fmod(f * 0.00913f, 2.0f) - 0.5f, 0.0f);
    }
    const auto gpu =
        evaluate(texture, HeightVolume{}, "result.x = texture(heights, in0.xyz).r;", coordinates);
    float worst = 0.0f;
    for (std::size_t i = 0; i < gpu.size(); ++i) {
        worst = std::max(worst, std::abs(gpu[i].x - sampleVolumeLinear(volume, coordinates[i])));
    }
    INFO("largest |GPU - CPU| " << worst << ", tolerance " << sampleTolerance(volume));
    CHECK(worst <= sampleTolerance(volume));
}

TEST_CASE("GLSL volume height and normals match their C++ twins", "[parity][normals]") {
    test::requireGlContext();
    const NoiseVolume volume = heightVolume();
    const Texture texture = makeNoiseTexture(volume);
    const std::vector<glm::vec4> points = poolPoints();
    HeightVolume field{&volume, 8.0f, 0.3f, volumeMean(volume), 0.0f};
    // A height is one sample times the height scale; a slope two heights over the step, for
    // forward e (x and z each), for central and the three points 2e (three-point's z slope:
    // hA - (hB + hC)/2, as much as two heights). A unit normal moves by at most as much.
    const float heightTolerance = field.heightScale * sampleTolerance(volume);
    for (float stepTexels : {1.0f, 2.0f}) {
        const glm::vec2 e = volumeWorldStep(field, stepTexels);
        const float forwardTolerance = 2.0f * std::sqrt(2.0f) * heightTolerance / e.x;
        const float centralTolerance = forwardTolerance / 2.0f;
        const float threeTolerance = centralTolerance;
        float worstHeight = 0.0f, worstThree = 0.0f, worstForward = 0.0f, worstCentral = 0.0f;
        for (float slice : {0.21f, 0.97f}) {
            field.slice = slice;
            const std::string step = std::to_string(stepTexels);
            const auto heights = evaluate(
                texture, field, "result.x = volumeHeight(heights, field, in0.xy);", points);
            const auto normals = [&](const std::string& function) {
                return evaluate(
                    texture, field,
                    "result.xyz = " + function + "(heights, field, in0.xy, " + step + ");", points);
            };
            const auto three = normals("volumeThreePointNormal");
            const auto forward = normals("volumeForwardNormal");
            const auto central = normals("volumeCentralNormal");
            for (std::size_t i = 0; i < points.size(); ++i) {
                const float x = points[i].x, z = points[i].y;
                worstHeight =
                    std::max(worstHeight, std::abs(heights[i].x - volumeHeight(field, x, z)));
                worstThree = std::max(worstThree,
                                      glm::length(glm::vec3(three[i]) -
                                                  volumeThreePointNormal(field, x, z, stepTexels)));
                worstForward = std::max(worstForward,
                                        glm::length(glm::vec3(forward[i]) -
                                                    volumeForwardNormal(field, x, z, stepTexels)));
                worstCentral = std::max(worstCentral,
                                        glm::length(glm::vec3(central[i]) -
                                                    volumeCentralNormal(field, x, z, stepTexels)));
            }
        }
        INFO("step " << stepTexels << " texels: largest |GPU - CPU| height " << worstHeight
                     << " m (tolerance " << heightTolerance << "), three-point " << worstThree
                     << " (" << threeTolerance << "), forward " << worstForward << " ("
                     << forwardTolerance << "), central " << worstCentral << " ("
                     << centralTolerance << ")");
        CHECK(worstHeight <= heightTolerance);
        CHECK(worstThree <= threeTolerance);
        CHECK(worstForward <= forwardTolerance);
        CHECK(worstCentral <= centralTolerance);
    }
}

// The height map of chapters 06-08 (shaders/06_fresnel_fog/height_map.frag): the volume at one
// time drawn into a 2D float texture, one texel per volume texel. Sampled bilinearly anywhere,
// it must give what the volume sampled trilinearly at that time gives, and so the same heights
// and normals (shaders/06_fresnel_fog/height_map.glsl).
TEST_CASE("The height map holds the volume at its time: the same heights and normals",
          "[parity][normals]") {
    test::requireGlContext();
    const NoiseVolume volume = heightVolume();
    const Texture texture = makeNoiseTexture(volume);
    const std::vector<glm::vec4> points = poolPoints();
    HeightVolume field{&volume, 8.0f, 0.3f, volumeMean(volume), 0.0f};
    const float heightTolerance = field.heightScale * sampleTolerance(volume);
    const float normalTolerance =
        2.0f * std::sqrt(2.0f) * heightTolerance / volumeWorldStep(field, 1.0f).x;
    const std::string declarations =
        std::string(kDeclarations) + "#include \"06_fresnel_fog/height_map.glsl\"\n";
    for (float slice : {0.0f, 0.21f, 0.97f}) {
        field.slice = slice;
        const Framebuffer map = test::drawHeightMap(texture, volume.width, volume.height, slice);
        auto both = [&](const std::string& body) {
            return test::evaluateGlsl("05_wave_normals/height_normals.glsl", body, {points},
                                      declarations, [&](const Program& program, int unit) {
                                          texture.bind(unit);
                                          program.set("heights", unit);
                                          map.color().bind(unit + 1);
                                          program.set("heightMap", unit + 1);
                                          program.set("field.poolWidth", field.poolWidth);
                                          program.set("field.heightScale", field.heightScale);
                                          program.set("field.mean", field.mean);
                                          program.set("field.slice", field.slice);
                                      });
        };
        const auto heights =
            both("result.x = mapHeight(in0.xy); result.y = volumeHeight(heights, field, in0.xy);");
        const auto three = both(
            "result.xyz = mapThreePointNormal(in0.xy, 1.0) - "
            "volumeThreePointNormal(heights, field, in0.xy, 1.0);");
        const auto forward = both(
            "result.xyz = mapForwardNormal(in0.xy, 1.0) - "
            "volumeForwardNormal(heights, field, in0.xy, 1.0);");
        const auto central = both(
            "result.xyz = mapCentralNormal(in0.xy, 1.0) - "
            "volumeCentralNormal(heights, field, in0.xy, 1.0);");
        float worstHeight = 0.0f, worstNormal = 0.0f, lowest = 1e9f, highest = -1e9f;
        for (std::size_t i = 0; i < points.size(); ++i) {
            lowest = std::min(lowest, heights[i].y);
            highest = std::max(highest, heights[i].y);
            worstHeight = std::max(worstHeight, std::abs(heights[i].x - heights[i].y));
            worstNormal =
                std::max({worstNormal, glm::length(glm::vec3(three[i])),
                          glm::length(glm::vec3(forward[i])), glm::length(glm::vec3(central[i]))});
        }
        INFO("slice " << slice << ": largest |map - volume| height " << worstHeight
                      << " m (tolerance " << heightTolerance << "), normal " << worstNormal << " ("
                      << normalTolerance << ")");
        CHECK(worstHeight <= heightTolerance);
        CHECK(worstNormal <= normalTolerance);
        // A comparison worth making: the heights span far more than the tolerance.
        CHECK(highest - lowest > 100.0f * heightTolerance);
    }
}
