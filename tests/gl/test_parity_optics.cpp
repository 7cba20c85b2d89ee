// shaders/06_fresnel_fog/optics.glsl against chapters/06_fresnel_fog/optics.cpp, on the real
// driver. Tolerances: the largest differences measured on llvmpipe are in the comments; the bounds
// leave room for a GPU's faster (less exact) arithmetic.
#include "chapters/06_fresnel_fog/optics.hpp"
#include "gl_context.hpp"

#include <catch2/catch.hpp>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include <algorithm>
#include <cmath>

using namespace water;

namespace {

// Cosines over [-0.1, 1.1] (to exercise the clamping) with the indices of both directions and
// of glass, and, from below, cosines packed around the critical angle.
struct FresnelCases {
    std::vector<glm::vec4> input;  // (cosTheta, n1, n2, 0)
    FresnelCases() {
        // The last: no change of index (water.ior = 1), where the equations would divide 0 by 0
        // at grazing incidence.
        const glm::vec2 media[] = {
            {kIorAir, kIorWater}, {kIorWater, kIorAir}, {1.0f, 1.5f}, {1.0f, 1.0f}};
        for (const glm::vec2 n : media) {
            for (int i = 0; i <= 240; ++i) {
                input.emplace_back(-0.1f + 0.005f * static_cast<float>(i), n.x, n.y, 0.0f);
            }
        }
        const float critical = criticalAngleDegrees(kIorWater, kIorAir);
        for (int i = -50; i <= 50; ++i) {
            const float degrees = critical + 0.02f * static_cast<float>(i);
            input.emplace_back(std::cos(glm::radians(degrees)), kIorWater, kIorAir, 0.0f);
        }
    }
};

}  // namespace

TEST_CASE("GLSL Fresnel terms match C++", "[parity][optics]") {
    const FresnelCases c;
    const auto gpu = test::evaluateGlsl("06_fresnel_fog/optics.glsl",
                                        "float f0 = fresnelF0(in0.y, in0.z);\n"
                                        "    result.x = schlickFresnel(in0.x, f0);\n"
                                        "    result.y = exactFresnel(in0.x, in0.y, in0.z);\n"
                                        "    result.z = schlickFresnelDirectional(in0.x, in0.y, "
                                        "in0.z);\n"
                                        "    result.w = textbookFresnel(in0.x);",
                                        {c.input});
    REQUIRE(gpu.size() == c.input.size());
    glm::vec4 largest(0.0f);
    int totalReflection = 0;
    for (std::size_t i = 0; i < gpu.size(); ++i) {
        const float cosTheta = c.input[i].x;
        const float n1 = c.input[i].y;
        const float n2 = c.input[i].z;
        const glm::vec4 cpu(schlickFresnel(cosTheta, fresnelF0(n1, n2)),
                            exactFresnel(cosTheta, n1, n2),
                            schlickFresnelDirectional(cosTheta, n1, n2), textbookFresnel(cosTheta));
        largest = glm::max(largest, glm::abs(gpu[i] - cpu));
        totalReflection += cpu.y == 1.0f && cosTheta > 0.0f ? 1 : 0;
    }
    INFO("largest differences: schlick " << largest.x << ", exact " << largest.y << ", directional "
                                         << largest.z << ", textbook " << largest.w);
    // Measured on llvmpipe: schlick, exact and directional 0 (the same float operations);
    // textbook 4.6e-4, from llvmpipe's approximate acos (the curve's slope is up to 3).
    CHECK(largest.x < 1e-5f);
    CHECK(largest.y < 1e-5f);
    CHECK(largest.z < 1e-5f);
    CHECK(largest.w < 2e-3f);
    // The grid reaches past the critical angle from below.
    CHECK(totalReflection > 100);
}

TEST_CASE("GLSL refraction matches C++ (and so the built-in refract)", "[parity][optics]") {
    std::vector<glm::vec4> incident, normal;
    for (int n = 0; n < 3; ++n) {
        const float tilt = 0.15f * static_cast<float>(n);
        const glm::vec3 up = glm::normalize(glm::vec3(tilt, 1.0f, -tilt));
        const glm::vec3 tangent = glm::normalize(glm::cross(up, glm::vec3(0.0f, 0.0f, 1.0f)));
        const glm::vec3 bitangent = glm::cross(tangent, up);
        for (int i = 0; i < 45; ++i) {
            for (int j = 0; j < 8; ++j) {
                const float polar = glm::radians(2.0f * static_cast<float>(i));
                const float azimuth = glm::radians(45.0f * static_cast<float>(j));
                const glm::vec3 along =
                    std::sin(polar) * (std::cos(azimuth) * tangent + std::sin(azimuth) * bitangent);
                // Into the water from above, and out of it from below.
                incident.emplace_back(along - std::cos(polar) * up, 0.0f);
                normal.emplace_back(up, kIorAir / kIorWater);
                incident.emplace_back(along + std::cos(polar) * up, 0.0f);
                normal.emplace_back(-up, kIorWater / kIorAir);
            }
        }
    }
    const auto gpu = test::evaluateGlsl(
        "06_fresnel_fog/optics.glsl",
        "result = vec4(refractDirection(in0.xyz, in1.xyz, in1.w), 0.0);", {incident, normal});
    float largest = 0.0f;
    int zero = 0;
    for (std::size_t i = 0; i < gpu.size(); ++i) {
        const glm::vec3 cpu =
            refractDirection(glm::vec3(incident[i]), glm::vec3(normal[i]), normal[i].w);
        largest = std::max(largest, glm::length(glm::vec3(gpu[i]) - cpu));
        zero += glm::length(cpu) == 0.0f ? 1 : 0;
    }
    INFO("largest difference " << largest);
    // Measured on llvmpipe: 8.5e-7.
    CHECK(largest < 4e-6f);
    CHECK(zero > 50);  // total internal reflection is in the grid
}
