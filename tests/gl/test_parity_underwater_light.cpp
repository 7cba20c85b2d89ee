// shaders/07_animated_water/underwater_light.glsl against
// chapters/07_animated_water/underwater_light.cpp, on the real driver.
#include "chapters/06_fresnel_fog/fog.hpp"
#include "chapters/06_fresnel_fog/optics.hpp"
#include "chapters/07_animated_water/underwater_light.hpp"
#include "gl_context.hpp"

#include <catch2/catch.hpp>
#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include <algorithm>
#include <cmath>

using namespace water;

namespace {

// Suns from below the horizon to overhead over flat and tilted (wave) normals, with points at
// several depths under a surface at height 0.25.
struct Cases {
    std::vector<glm::vec4> toSun, normal, point;  // point.w = the depth below the surface
    Cases() {
        for (int s = 0; s < 12; ++s) {
            const float elevation = glm::radians(-10.0f + 9.0f * static_cast<float>(s));
            const float azimuth = glm::radians(37.0f * static_cast<float>(s));
            const glm::vec3 sun(std::cos(elevation) * std::cos(azimuth), std::sin(elevation),
                                std::cos(elevation) * std::sin(azimuth));
            for (int n = 0; n < 6; ++n) {
                const float tilt = glm::radians(5.0f * static_cast<float>(n));
                const float turn = glm::radians(60.0f * static_cast<float>(n));
                const glm::vec3 up(std::sin(tilt) * std::cos(turn), std::cos(tilt),
                                   std::sin(tilt) * std::sin(turn));
                for (int d = 0; d < 5; ++d) {
                    const float depth = 0.6f * static_cast<float>(d);
                    toSun.emplace_back(sun, 0.0f);
                    normal.emplace_back(up, 0.0f);
                    point.emplace_back(-1.0f + 0.3f * static_cast<float>(n), 0.25f - depth,
                                       0.7f - 0.2f * static_cast<float>(s), depth);
                }
            }
        }
    }
};

}  // namespace

TEST_CASE("GLSL underwater sunlight matches C++", "[parity][underwater]") {
    const Cases c;
    const std::string ior = std::to_string(kIorWater);
    const auto direction =
        test::evaluateGlsl("07_animated_water/underwater_light.glsl",
                           "vec3 d = refractedSunDirection(in0.xyz, in1.xyz, " + ior +
                               ");\n"
                               "    result = vec4(d, sunTransmittance(in0.xyz, in1.xyz, " +
                               ior + "));",
                           {c.toSun, c.normal});
    const auto light =
        test::evaluateGlsl("07_animated_water/underwater_light.glsl",
                           "vec3 d = refractedSunDirection(in0.xyz, in1.xyz, " + ior +
                               ");\n"
                               "    result = vec4(underwaterSunLight(in0.xyz, in1.xyz, " +
                               ior +
                               ", in2.w, clearWaterAbsorption()),\n"
                               "                  waterPathLength(d, in2.w));",
                           {c.toSun, c.normal, c.point});
    const auto entry =
        test::evaluateGlsl("07_animated_water/underwater_light.glsl",
                           "vec3 d = refractedSunDirection(in0.xyz, in1.xyz, " + ior +
                               ");\n"
                               "    result = vec4(surfaceEntryPoint(in2.xyz, d, 0.25), 0.0);",
                           {c.toSun, c.normal, c.point});
    float largestDirection = 0.0f, largestTransmittance = 0.0f, largestLight = 0.0f;
    float largestPath = 0.0f, largestEntry = 0.0f;
    int lit = 0;
    for (std::size_t i = 0; i < direction.size(); ++i) {
        const glm::vec3 sun(c.toSun[i]);
        const glm::vec3 n(c.normal[i]);
        const glm::vec3 p(c.point[i]);
        const float depth = c.point[i].w;
        const glm::vec3 d = refractedSunDirection(sun, n, kIorWater);
        if (glm::length(d) == 0.0f) {
            CHECK(glm::length(glm::vec3(direction[i])) == 0.0f);
            continue;  // no light: path and entry point are meaningless
        }
        ++lit;
        largestDirection = std::max(largestDirection, glm::length(glm::vec3(direction[i]) - d));
        largestTransmittance = std::max(
            largestTransmittance, std::abs(direction[i].w - sunTransmittance(sun, n, kIorWater)));
        const glm::vec3 cpuLight =
            underwaterSunLight(sun, n, kIorWater, depth, clearWaterAbsorption());
        largestLight = std::max(largestLight, glm::length(glm::vec3(light[i]) - cpuLight));
        largestPath = std::max(largestPath, std::abs(light[i].w - waterPathLength(d, depth)));
        largestEntry = std::max(largestEntry,
                                glm::length(glm::vec3(entry[i]) - surfaceEntryPoint(p, d, 0.25f)));
    }
    INFO("largest differences: direction "
         << largestDirection << ", transmittance " << largestTransmittance << ", light "
         << largestLight << ", path " << largestPath << ", entry " << largestEntry);
    CHECK(lit > 250);
    // Measured on llvmpipe: direction 6e-8, transmittance 1.2e-7, light 2.2e-7, path 2.4e-7,
    // entry 1.3e-7 (paths up to 3.7, entry points up to 2.5 from the origin).
    CHECK(largestDirection < 2e-6f);
    CHECK(largestTransmittance < 2e-6f);
    CHECK(largestLight < 2e-6f);
    CHECK(largestPath < 1e-5f);
    CHECK(largestEntry < 1e-5f);
}
