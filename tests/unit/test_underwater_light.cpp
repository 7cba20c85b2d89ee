// The sun's light under a flat surface, worked out by hand (the arithmetic is in the comments).
#include "chapters/07_animated_water/underwater_light.hpp"

#include "chapters/06_fresnel_fog/fog.hpp"
#include "chapters/06_fresnel_fog/optics.hpp"

#include <catch2/catch.hpp>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include <cmath>

using namespace water;

namespace {

const glm::vec3 kUp(0.0f, 1.0f, 0.0f);

// The unit vector towards a sun at `elevation` degrees above the horizon, in the x-y plane.
glm::vec3 sunAt(float elevationDegrees) {
    const float e = glm::radians(elevationDegrees);
    return {std::cos(e), std::sin(e), 0.0f};
}

}  // namespace

TEST_CASE("the sun overhead goes straight down, less the reflected F0", "[underwater]") {
    const glm::vec3 d = refractedSunDirection(kUp, kUp, kIorWater);
    CHECK(glm::length(d - (-kUp)) < 1e-6f);
    // 1 - ((1 - 1.333) / 2.333)^2 = 1 - 0.0203732 = 0.9796268
    CHECK(sunTransmittance(kUp, kUp, kIorWater) == Approx(0.9796268f).epsilon(1e-6));
    CHECK(waterPathLength(d, 2.0f) == Approx(2.0f));
    // 2 m down: 0.9796268 * (exp(-0.68), exp(-0.113), exp(-0.01844))
    //         = (0.4962956, 0.8749543, 0.9617280)
    CHECK(refractedBeamWidening(kUp, kUp, kIorWater) == Approx(1.0f));
    const glm::vec3 light = underwaterSunLight(kUp, kUp, kIorWater, 2.0f, clearWaterAbsorption());
    CHECK(light.r == Approx(0.4962956f).epsilon(1e-5));
    CHECK(light.g == Approx(0.8749543f).epsilon(1e-5));
    CHECK(light.b == Approx(0.9617280f).epsilon(1e-5));
}

TEST_CASE("the sun at 45 degrees is bent to 32.0 degrees from the vertical", "[underwater]") {
    const glm::vec3 d = refractedSunDirection(sunAt(45.0f), kUp, kIorWater);
    // The light travels away from the sun: -x. sin t = sin 45 / 1.333 = 0.5304627,
    // cos t = 0.8477083.
    CHECK(d.x == Approx(-0.5304627f).epsilon(1e-5));
    CHECK(d.y == Approx(-0.8477083f).epsilon(1e-5));
    CHECK(glm::degrees(std::acos(-d.y)) == Approx(32.0367f).epsilon(1e-4));
    // 1 - F(45 degrees) = 1 - 0.0278984 = 0.9721016
    CHECK(sunTransmittance(sunAt(45.0f), kUp, kIorWater) == Approx(0.9721016f).epsilon(1e-5));
    // Path to 3 m deep: 3 / 0.8477083 = 3.5389533, longer than the depth.
    const float path = waterPathLength(d, 3.0f);
    CHECK(path == Approx(3.5389533f).epsilon(1e-5));
    // The beam is cos t / cos i = 0.8477083 / 0.7071068 = 1.1988405 times wider across.
    CHECK(refractedBeamWidening(sunAt(45.0f), kUp, kIorWater) == Approx(1.1988405f).epsilon(1e-5));
    // 0.9721016 / 1.1988405 * exp(-sigma * 3.5389533) = (0.2434378, 0.6639153, 0.7848372)
    const glm::vec3 light =
        underwaterSunLight(sunAt(45.0f), kUp, kIorWater, 3.0f, clearWaterAbsorption());
    CHECK(light.r == Approx(0.2434378f).epsilon(1e-4));
    CHECK(light.g == Approx(0.6639153f).epsilon(1e-4));
    CHECK(light.b == Approx(0.7848372f).epsilon(1e-4));
}

TEST_CASE("under flat water a floor gets its dry light less what is reflected and absorbed",
          "[underwater]") {
    // A flat surface bends the beam but does not change its footprint on a horizontal floor:
    // the floor's irradiance is (1 - F) exp(-sigma L) cos theta_i of the sun's, never more than
    // the dry floor's cos theta_i. (Lit with the refracted N.L alone it was cos t / cos i, 1.2
    // at 45 degrees and 1.35 for the pool's sun at 56.5 degrees, brighter than dry.)
    const glm::vec3 noAbsorption(0.0f);
    for (float elevation : {90.0f, 60.0f, 45.0f, 33.5f, 10.0f}) {
        const glm::vec3 sun = sunAt(elevation);
        const glm::vec3 down = refractedSunDirection(sun, kUp, kIorWater);
        const float dry = glm::dot(kUp, sun);
        const float wet =
            underwaterSunLight(sun, kUp, kIorWater, 2.0f, noAbsorption).g * glm::dot(kUp, -down);
        CHECK(wet == Approx(sunTransmittance(sun, kUp, kIorWater) * dry).epsilon(1e-5));
        CHECK(wet <= dry);
    }
}

TEST_CASE("a low sun: 30 degrees above the horizon, 40.5 degrees below the surface",
          "[underwater]") {
    // Incidence 60 degrees: sin t = 0.8660254 / 1.333 = 0.6496815, t = 40.5176 degrees.
    const glm::vec3 d = refractedSunDirection(sunAt(30.0f), kUp, kIorWater);
    CHECK(glm::degrees(std::acos(-d.y)) == Approx(40.5176f).epsilon(1e-4));
    // 1 - F(60 degrees) = 1 - 0.0596909
    CHECK(sunTransmittance(sunAt(30.0f), kUp, kIorWater) == Approx(0.9403091f).epsilon(1e-5));
    // However low the sun, the light under water stays inside the critical angle.
    const glm::vec3 grazing = refractedSunDirection(sunAt(0.5f), kUp, kIorWater);
    CHECK(glm::degrees(std::acos(-grazing.y)) < criticalAngleDegrees(kIorWater, kIorAir));
    CHECK(glm::degrees(std::acos(-grazing.y)) > 48.5f);
}

TEST_CASE("no sunlight enters from behind the surface", "[underwater]") {
    CHECK(glm::length(refractedSunDirection(sunAt(-10.0f), kUp, kIorWater)) == 0.0f);
    CHECK(sunTransmittance(sunAt(-10.0f), kUp, kIorWater) == 0.0f);
    const glm::vec3 light =
        underwaterSunLight(sunAt(-10.0f), kUp, kIorWater, 1.0f, clearWaterAbsorption());
    CHECK(glm::length(light) == 0.0f);
    // A zero direction gives a long, finite path, not a division by zero.
    CHECK(std::isfinite(waterPathLength(glm::vec3(0.0f), 1.0f)));
}

TEST_CASE("a wave normal tilts the refracted light", "[underwater]") {
    // The sun overhead on a surface tilted 10 degrees towards +x: incidence 10 degrees,
    // sin t = sin 10 / 1.333 = 0.1302687, t = 7.4851 degrees from -n, which leans 10 degrees
    // towards -x: the light bends towards it and leaves 10 - 7.4851 = 2.5149 degrees from
    // the vertical, towards -x.
    const glm::vec3 n(std::sin(glm::radians(10.0f)), std::cos(glm::radians(10.0f)), 0.0f);
    const glm::vec3 d = refractedSunDirection(kUp, n, kIorWater);
    CHECK(glm::degrees(std::atan2(d.x, -d.y)) == Approx(-2.5149f).epsilon(1e-3));
    CHECK(glm::length(d) == Approx(1.0f).epsilon(1e-6));
}

TEST_CASE("the surface entry point of the light through a point", "[underwater]") {
    const glm::vec3 d = refractedSunDirection(sunAt(45.0f), kUp, kIorWater);
    // P = (1, -2, 0.5) under a surface at 0.5: 2.5 up along the ray, tan t = 0.6257609, so
    // 2.5 * 0.6257609 = 1.5644023 back towards the sun: S = (2.5644023, 0.5, 0.5).
    const glm::vec3 p(1.0f, -2.0f, 0.5f);
    const glm::vec3 s = surfaceEntryPoint(p, d, 0.5f);
    CHECK(s.x == Approx(2.5644023f).epsilon(1e-5));
    CHECK(s.y == Approx(0.5f));
    CHECK(s.z == Approx(0.5f));
    // Going back down from S along the light for the path length lands on P.
    const glm::vec3 back = s + d * waterPathLength(d, 0.5f - p.y);
    CHECK(glm::length(back - p) < 1e-5f);
    // The sun overhead: straight above.
    const glm::vec3 above = surfaceEntryPoint(p, -kUp, 0.5f);
    CHECK(glm::length(above - glm::vec3(1.0f, 0.5f, 0.5f)) < 1e-6f);
}
