// shaders/01_ads_lighting/lighting.glsl against chapters/01_ads_lighting/lighting.cpp, on the real
// driver.
#include "chapters/01_ads_lighting/lighting.hpp"
#include "gl_context.hpp"

#include <catch2/catch.hpp>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include <cmath>

using namespace water;

namespace {

glm::vec3 direction(float azimuthDegrees, float elevationDegrees) {
    const float a = glm::radians(azimuthDegrees);
    const float e = glm::radians(elevationDegrees);
    return {std::cos(e) * std::cos(a), std::sin(e), std::cos(e) * std::sin(a)};
}

// A grid of normals, light and view directions (above and below the surface) and exponents.
struct Cases {
    std::vector<glm::vec4> normal, toLight, toViewer, extra;
    Cases() {
        const float exponents[] = {1.0f, 12.8f, 51.2f, 76.8f};
        for (int n = 0; n < 3; ++n) {
            for (int l = 0; l < 12; ++l) {
                for (int v = 0; v < 12; ++v) {
                    normal.emplace_back(direction(30.0f * static_cast<float>(n),
                                                  90.0f - 25.0f * static_cast<float>(n)),
                                        0.0f);
                    toLight.emplace_back(direction(30.0f * static_cast<float>(l),
                                                   -30.0f + 10.0f * static_cast<float>(l)),
                                         0.0f);
                    toViewer.emplace_back(direction(-40.0f + 33.0f * static_cast<float>(v),
                                                    75.0f - 9.0f * static_cast<float>(v)),
                                          0.0f);
                    extra.emplace_back(exponents[(l + v) % 4], 0.3f + 0.05f * static_cast<float>(v),
                                       0.9f - 0.05f * static_cast<float>(l), 0.0f);
                }
            }
        }
    }
};

}  // namespace

TEST_CASE("GLSL diffuse and specular terms match C++", "[parity][lighting]") {
    const Cases c;
    const auto gpu =
        test::evaluateGlsl("01_ads_lighting/lighting.glsl",
                           "vec3 n = in0.xyz, l = in1.xyz, v = in2.xyz; float a = in3.x;\n"
                           "    result.x = diffuseTerm(vec3(1.0), vec3(in3.y), n, l).x;\n"
                           "    result.y = phongSpecular(n, l, v, a);\n"
                           "    result.z = blinnPhongSpecular(n, l, v, a);\n"
                           "    result.w = specularTerm(vec3(in3.z), vec3(0.5), result.y).x;",
                           {c.normal, c.toLight, c.toViewer, c.extra});
    REQUIRE(gpu.size() == c.normal.size());
    int nonZeroSpecular = 0;
    for (std::size_t i = 0; i < gpu.size(); ++i) {
        const glm::vec3 n(c.normal[i]);
        const glm::vec3 l(c.toLight[i]);
        const glm::vec3 v(c.toViewer[i]);
        const float a = c.extra[i].x;
        INFO("case " << i);
        CHECK(gpu[i].x ==
              Approx(diffuseTerm(glm::vec3(1.0f), glm::vec3(c.extra[i].y), n, l).x).margin(1e-5));
        const float phong = phongSpecular(n, l, v, a);
        CHECK(gpu[i].y == Approx(phong).epsilon(1e-3).margin(1e-5));
        CHECK(gpu[i].z == Approx(blinnPhongSpecular(n, l, v, a)).epsilon(1e-3).margin(1e-5));
        CHECK(gpu[i].w == Approx(specularTerm(glm::vec3(c.extra[i].z), glm::vec3(0.5f), phong).x)
                              .epsilon(1e-3)
                              .margin(1e-5));
        nonZeroSpecular += phong > 0.01f ? 1 : 0;
    }
    // The grid must exercise highlights, not only zeros.
    CHECK(nonZeroSpecular > 20);
}

TEST_CASE("GLSL ambient term matches C++", "[parity][lighting]") {
    std::vector<glm::vec4> global, ka;
    for (const Material& m : materialPresets()) {
        global.emplace_back(0.2f, 0.5f, 1.0f, 0.0f);
        ka.emplace_back(m.ambient, 0.0f);
    }
    const auto gpu =
        test::evaluateGlsl("01_ads_lighting/lighting.glsl",
                           "result = vec4(ambientTerm(in0.xyz, in1.xyz), 1.0);", {global, ka});
    for (std::size_t i = 0; i < gpu.size(); ++i) {
        const glm::vec3 cpu = ambientTerm(glm::vec3(global[i]), glm::vec3(ka[i]));
        CHECK(gpu[i].x == Approx(cpu.x).margin(1e-6));
        CHECK(gpu[i].y == Approx(cpu.y).margin(1e-6));
        CHECK(gpu[i].z == Approx(cpu.z).margin(1e-6));
    }
}
