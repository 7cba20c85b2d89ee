// The views of chapter 08's shadow maps: every point of the box they cover lands inside the map,
// and the nearer to the light, the smaller its depth.
#include "chapters/08_caustics/sun_shadows.hpp"

#include <catch2/catch.hpp>
#include <glm/geometric.hpp>

using namespace water;

TEST_CASE("a light view holds its box, nearer to the light is shallower", "[shadows]") {
    const glm::vec3 toSun = glm::normalize(glm::vec3(-0.45f, 0.55f, -0.7f));
    const glm::vec3 centre(0.0f, -0.8f, 0.0f);
    const glm::vec3 half(8.0f, 1.6f, 8.0f);
    const glm::mat4 toMap = shadowTextureMatrix(lightView(toSun, centre, half));
    for (int corner = 0; corner < 8; ++corner) {
        const glm::vec3 sign((corner & 1) ? 1.0f : -1.0f, (corner & 2) ? 1.0f : -1.0f,
                             (corner & 4) ? 1.0f : -1.0f);
        const glm::vec4 m = toMap * glm::vec4(centre + sign * half, 1.0f);
        for (int axis = 0; axis < 3; ++axis) {
            CHECK(m[axis] >= -1e-5f);
            CHECK(m[axis] <= 1.0f + 1e-5f);
        }
    }
    // A point and the same point moved towards the sun: the same place in the map, less deep.
    const glm::vec4 floor = toMap * glm::vec4(1.0f, -2.0f, 1.0f, 1.0f);
    const glm::vec4 lifted = toMap * glm::vec4(glm::vec3(1.0f, -2.0f, 1.0f) + toSun, 1.0f);
    CHECK(lifted.x == Approx(floor.x).margin(1e-5));
    CHECK(lifted.y == Approx(floor.y).margin(1e-5));
    CHECK(lifted.z < floor.z);
}

TEST_CASE("a light straight from above needs another up", "[shadows]") {
    const glm::mat4 toMap = shadowTextureMatrix(
        lightView(glm::vec3(0.0f, 1.0f, 0.0f), glm::vec3(0.0f), glm::vec3(1.0f)));
    const glm::vec4 top = toMap * glm::vec4(0.0f, 1.0f, 0.0f, 1.0f);
    const glm::vec4 bottom = toMap * glm::vec4(0.0f, -1.0f, 0.0f, 1.0f);
    CHECK(top.z == Approx(0.0f).margin(1e-5));
    CHECK(bottom.z == Approx(1.0f).margin(1e-5));
}
