// shaders/02_reflection_refraction/water.glsl against
// chapters/02_reflection_refraction/water_math.cpp, on the real driver.
#include "chapters/02_reflection_refraction/water_math.hpp"
#include "gl_context.hpp"

#include <catch2/catch.hpp>
#include <glm/gtc/matrix_transform.hpp>

using namespace water;

TEST_CASE("GLSL projected texture coordinates match C++", "[parity][water]") {
    // A camera above the water looking down at the pool, and points on the water plane.
    const glm::mat4 view = glm::lookAt(glm::vec3(-0.8f, 3.0f, 8.2f), glm::vec3(0.2f, -1.0f, -0.8f),
                                       glm::vec3(0.0f, 1.0f, 0.0f));
    const glm::mat4 projection = glm::perspective(glm::radians(60.0f), 16.0f / 9.0f, 0.05f, 200.0f);
    const glm::mat4 viewProj = projection * view;
    std::vector<glm::vec4> clip;
    std::vector<glm::vec3> world;
    for (int i = 0; i < 16; ++i) {
        for (int j = 0; j < 16; ++j) {
            const glm::vec3 p(-4.0f + 0.5f * static_cast<float>(i), 0.0f,
                              -4.0f + 0.5f * static_cast<float>(j));
            world.push_back(p);
            clip.push_back(viewProj * glm::vec4(p, 1.0f));
        }
    }
    const auto gpu = test::evaluateGlsl("02_reflection_refraction/water.glsl",
                                        "result = vec4(projectedTexCoord(in0), 0.0, 1.0);", {clip});
    for (std::size_t i = 0; i < gpu.size(); ++i) {
        const glm::vec2 cpu = projectedTexCoord(viewProj, world[i]);
        INFO("point " << world[i].x << ", " << world[i].z);
        CHECK(gpu[i].x == Approx(cpu.x).margin(1e-5));
        CHECK(gpu[i].y == Approx(cpu.y).margin(1e-5));
    }
}

TEST_CASE("GLSL clip distances keep the same side as the C++ planes", "[parity][water]") {
    std::vector<glm::vec4> planes, points;
    for (float h : {-1.0f, 0.0f, 0.3f}) {
        for (float offset : {0.0f, 0.05f, 0.2f}) {
            for (float y = -2.0f; y <= 2.0f; y += 0.25f) {
                planes.push_back(clipPlaneAbove(h, offset));
                points.emplace_back(0.5f, y, -1.0f, 0.0f);
                planes.push_back(clipPlaneBelow(h, offset));
                points.emplace_back(-0.5f, y, 2.0f, 0.0f);
            }
        }
    }
    const auto gpu =
        test::evaluateGlsl("02_reflection_refraction/water.glsl",
                           "result = vec4(clipDistance(in0, in1.xyz));", {planes, points});
    for (std::size_t i = 0; i < gpu.size(); ++i) {
        const float cpu = clipDistance(planes[i], glm::vec3(points[i]));
        INFO("plane " << planes[i].y << ", " << planes[i].w << " at y = " << points[i].y);
        CHECK(gpu[i].x == Approx(cpu).margin(1e-6));
    }
}
