// shaders/08_caustics/caustics.glsl against chapters/08_caustics/caustics.cpp, on the real driver.
#include "chapters/06_fresnel_fog/optics.hpp"
#include "chapters/08_caustics/caustics.hpp"
#include "gl_context.hpp"

#include <catch2/catch.hpp>
#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include <algorithm>
#include <cmath>

using namespace water;

TEST_CASE("GLSL light bands match C++", "[parity][caustics]") {
    std::vector<glm::vec4> input;  // (noise, sharpness, x, z)
    for (float sharpness : {1.0f, kPaperBandSharpness, 8.0f}) {
        for (int i = 0; i <= 400; ++i) {
            const float noise = -1.0f + 0.005f * static_cast<float>(i);
            input.emplace_back(noise, sharpness, 0.37f * noise, -0.6f * noise);
        }
    }
    const auto gpu = test::evaluateGlsl(
        "08_caustics/caustics.glsl",
        "result.x = lightBand(in0.x, in0.y);\n"
        "    result.yz = bandLookupPosition(in0.zw, 8.0);\n"
        "    result.w = addCaustics(vec3(0.4, 0.7, 0.9), result.x, 0.6, vec3(0.8, 1.0, 0.9)).z;",
        {input});
    glm::vec4 largest(0.0f);
    for (std::size_t i = 0; i < gpu.size(); ++i) {
        const float band = lightBand(input[i].x, input[i].y);
        const glm::vec2 lookup = bandLookupPosition({input[i].z, input[i].w}, 8.0f);
        const float added = addCaustics({0.4f, 0.7f, 0.9f}, band, 0.6f, {0.8f, 1.0f, 0.9f}).z;
        largest = glm::max(largest, glm::abs(gpu[i] - glm::vec4(band, lookup, added)));
    }
    INFO("largest differences: band " << largest.x << ", lookup " << largest.y << ", " << largest.z
                                      << ", added " << largest.w);
    // Measured on llvmpipe: band 4.2e-7 (its sin and pow), lookup 0, added 6e-8.
    CHECK(largest.x < 2e-5f);
    CHECK(largest.y < 1e-6f);
    CHECK(largest.z < 1e-6f);
    CHECK(largest.w < 2e-5f);
}

TEST_CASE("GLSL caustic projection and area ratio match C++", "[parity][caustics]") {
    // Surface points with wave normals and suns; each case is one vertex of a cell whose other
    // corners are the point moved by (0.1, 0), (0.1, 0.1), (0, 0.1) with tilted normals.
    std::vector<glm::vec4> point, normal, sun;
    for (int i = 0; i < 16; ++i) {
        for (int j = 0; j < 16; ++j) {
            const float x = -1.5f + 0.2f * static_cast<float>(i);
            const float z = -1.5f + 0.2f * static_cast<float>(j);
            point.emplace_back(x, 0.05f * std::sin(3.0f * x + z), z, 0.0f);
            const float dx = 0.15f * std::cos(3.0f * x + z);
            const float dz = 0.05f * std::cos(2.0f * z - x);
            normal.emplace_back(glm::normalize(glm::vec3(-dx, 1.0f, -dz)), 0.0f);
            const float elevation = glm::radians(20.0f + 4.5f * static_cast<float>(j));
            const float azimuth = glm::radians(23.0f * static_cast<float>(i));
            sun.emplace_back(std::cos(elevation) * std::cos(azimuth), std::sin(elevation),
                             std::cos(elevation) * std::sin(azimuth), 0.0f);
        }
    }
    const std::string ior = std::to_string(kIorWater);
    const auto landed = test::evaluateGlsl(
        "08_caustics/caustics.glsl",
        "result = vec4(causticLandingPoint(in0.xyz, in1.xyz, in2.xyz, " + ior + ", -2.0), 0.0);",
        {point, normal, sun});
    // The per-cell area ratio, from the four landed corners computed in the shader.
    const auto ratio = test::evaluateGlsl(
        "08_caustics/caustics.glsl",
        "vec3 p0 = in0.xyz, p1 = p0 + vec3(0.1, 0.01, 0.0), p2 = p0 + vec3(0.1, -0.02, 0.1),\n"
        "         p3 = p0 + vec3(0.0, 0.015, 0.1);\n"
        "    vec3 n0 = in1.xyz, n1 = normalize(n0 + vec3(0.04, 0.0, 0.0)),\n"
        "         n2 = normalize(n0 + vec3(0.0, 0.0, -0.05)), n3 = normalize(n0 + vec3(-0.03, "
        "0.0, 0.02));\n"
        "    vec3 l0 = causticLandingPoint(p0, n0, in2.xyz, " +
            ior + ", -2.0);\n    vec3 l1 = causticLandingPoint(p1, n1, in2.xyz, " + ior +
            ", -2.0);\n    vec3 l2 = causticLandingPoint(p2, n2, in2.xyz, " + ior +
            ", -2.0);\n    vec3 l3 = causticLandingPoint(p3, n3, in2.xyz, " + ior +
            ", -2.0);\n"
            "    float surface = horizontalQuadArea(p0, p1, p2, p3);\n"
            "    float floorArea = horizontalQuadArea(l0, l1, l2, l3);\n"
            "    result = vec4(surface, floorArea, causticBrightness(surface, floorArea, 50.0),\n"
            "                  horizontalTriangleArea(l0, l1, l2) + "
            "parallelogramArea(l1.xz - l0.xz, l3.xz - l0.xz));",
        {point, normal, sun});
    float largestLanded = 0.0f;
    glm::vec4 largestRatio(0.0f);
    float brightest = 0.0f;
    for (std::size_t i = 0; i < landed.size(); ++i) {
        const glm::vec3 p0(point[i]);
        const glm::vec3 n0(normal[i]);
        const glm::vec3 toSun(sun[i]);
        largestLanded = std::max(largestLanded,
                                 glm::length(glm::vec3(landed[i]) -
                                             causticLandingPoint(p0, n0, toSun, kIorWater, -2.0f)));
        const std::array<glm::vec3, 4> p = {p0, p0 + glm::vec3(0.1f, 0.01f, 0.0f),
                                            p0 + glm::vec3(0.1f, -0.02f, 0.1f),
                                            p0 + glm::vec3(0.0f, 0.015f, 0.1f)};
        const std::array<glm::vec3, 4> n = {n0, glm::normalize(n0 + glm::vec3(0.04f, 0.0f, 0.0f)),
                                            glm::normalize(n0 + glm::vec3(0.0f, 0.0f, -0.05f)),
                                            glm::normalize(n0 + glm::vec3(-0.03f, 0.0f, 0.02f))};
        std::array<glm::vec3, 4> l;
        for (std::size_t k = 0; k < 4; ++k) {
            l[k] = causticLandingPoint(p[k], n[k], toSun, kIorWater, -2.0f);
        }
        const float surface = horizontalQuadArea(p[0], p[1], p[2], p[3]);
        const float floorArea = horizontalQuadArea(l[0], l[1], l[2], l[3]);
        const float brightness = causticBrightness(surface, floorArea, 50.0f);
        const glm::vec4 cpu(surface, floorArea, brightness,
                            horizontalTriangleArea(l[0], l[1], l[2]) +
                                parallelogramArea({l[1].x - l[0].x, l[1].z - l[0].z},
                                                  {l[3].x - l[0].x, l[3].z - l[0].z}));
        // Relative for the brightness (it is a ratio of small areas), absolute for the rest.
        glm::vec4 difference = glm::abs(ratio[i] - cpu);
        difference.z /= brightness;
        largestRatio = glm::max(largestRatio, difference);
        brightest = std::max(brightest, brightness);
    }
    INFO("largest differences: landed "
         << largestLanded << "; surface area " << largestRatio.x << ", landed area "
         << largestRatio.y << ", brightness (relative) " << largestRatio.z
         << ", triangle + parallelogram " << largestRatio.w << "; brightest cell " << brightest);
    CHECK(brightest == 50.0f);  // the grid reaches a focus: the cap is exercised
    // Measured on llvmpipe: landed 3.6e-7; surface area 2.8e-9, landed area 4.2e-8,
    // brightness 5.3e-5 relative (near a focus, where the landed area is the difference of
    // nearly equal products), triangle + parallelogram 7.9e-8 (cell areas about 0.01).
    CHECK(largestLanded < 4e-6f);
    CHECK(largestRatio.x < 3e-8f);
    CHECK(largestRatio.y < 4e-7f);
    CHECK(largestRatio.z < 5e-4f);
    CHECK(largestRatio.w < 8e-7f);
}
