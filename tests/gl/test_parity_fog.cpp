// shaders/06_fresnel_fog/fog.glsl against chapters/06_fresnel_fog/fog.cpp, on the real driver.
#include "chapters/06_fresnel_fog/fog.hpp"
#include "gl_context.hpp"

#include <catch2/catch.hpp>
#include <glm/common.hpp>

#include <algorithm>

using namespace water;

TEST_CASE("GLSL fog factors match C++", "[parity][fog]") {
    // (distance, linear start, linear end, density) and (direction height, sky height).
    std::vector<glm::vec4> fog, sky;
    const glm::vec2 ranges[] = {{5.0f, 40.0f}, {0.0f, 12.0f}, {8.0f, 8.0f}};
    for (const glm::vec2 range : ranges) {
        for (float density : {0.02f, 0.1f, 0.35f}) {
            for (int i = 0; i <= 60; ++i) {
                fog.emplace_back(0.75f * static_cast<float>(i), range.x, range.y, density);
                sky.emplace_back(-0.2f + 0.02f * static_cast<float>(i), density, 0.0f, 0.0f);
            }
        }
    }
    const auto gpu = test::evaluateGlsl("06_fresnel_fog/fog.glsl",
                                        "result.x = linearFog(in0.x, in0.y, in0.z);\n"
                                        "    result.y = expFog(in0.x, in0.w);\n"
                                        "    result.z = exp2Fog(in0.x, in0.w);\n"
                                        "    result.w = skyFog(in1.x, in1.y);",
                                        {fog, sky});
    glm::vec4 largest(0.0f);
    for (std::size_t i = 0; i < gpu.size(); ++i) {
        const glm::vec4& f = fog[i];
        const glm::vec4 cpu(linearFog(f.x, f.y, f.z), expFog(f.x, f.w), exp2Fog(f.x, f.w),
                            skyFog(sky[i].x, sky[i].y));
        largest = glm::max(largest, glm::abs(gpu[i] - cpu));
    }
    INFO("largest differences: linear " << largest.x << ", exp " << largest.y << ", exp2 "
                                        << largest.z << ", sky " << largest.w);
    // Measured on llvmpipe: linear 0, exp 1.2e-7, exp2 1.2e-7, sky 0.
    CHECK(largest.x < 1e-6f);
    CHECK(largest.y < 2e-6f);
    CHECK(largest.z < 2e-6f);
    CHECK(largest.w < 1e-6f);
}

TEST_CASE("GLSL Beer-Lambert transmittance matches C++", "[parity][fog]") {
    std::vector<glm::vec4> input;  // (distance, sigma scale)
    for (int i = 0; i <= 80; ++i) {
        for (float scale : {1.0f, 4.0f, 20.0f}) {
            input.emplace_back(0.25f * static_cast<float>(i), scale, 0.0f, 0.0f);
        }
    }
    const auto gpu = test::evaluateGlsl(
        "06_fresnel_fog/fog.glsl",
        "result = vec4(beerLambertTransmittance(clearWaterAbsorption() * in0.y, in0.x), 0.0);",
        {input});
    float largest = 0.0f;
    for (std::size_t i = 0; i < gpu.size(); ++i) {
        const glm::vec3 cpu =
            beerLambertTransmittance(clearWaterAbsorption() * input[i].y, input[i].x);
        const glm::vec3 difference = glm::abs(glm::vec3(gpu[i]) - cpu);
        largest = std::max({largest, difference.x, difference.y, difference.z});
    }
    INFO("largest difference " << largest);
    // Measured on llvmpipe: 1.8e-7.
    CHECK(largest < 2e-6f);
}
