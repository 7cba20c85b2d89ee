// Fresnel, Snell and total internal reflection against values worked out by hand (the
// arithmetic is in the comments), and the textbook's curve beside the Fresnel equations.
#include "chapters/06_fresnel_fog/optics.hpp"

#include <catch2/catch.hpp>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include <algorithm>
#include <cmath>

using namespace water;

namespace {

float cosDegrees(float degrees) {
    return std::cos(glm::radians(degrees));
}

// The largest |a(theta) - b(theta)| over theta in [0, 90] degrees, in steps of 0.01 degrees.
template <typename A, typename B>
float maxDifferenceOverAngles(A a, B b) {
    float largest = 0.0f;
    for (int i = 0; i <= 9000; ++i) {
        const float c = cosDegrees(0.01f * static_cast<float>(i));
        largest = std::max(largest, std::abs(a(c) - b(c)));
    }
    return largest;
}

}  // namespace

TEST_CASE("F0 of air and water is 0.0204", "[optics]") {
    // (1 - 1.333) / (1 + 1.333) = -0.333 / 2.333 = -0.1427347; squared 0.0203732
    CHECK(fresnelF0(kIorAir, kIorWater) == Approx(0.0203732f).epsilon(1e-5));
    CHECK(fresnelF0(kIorWater, kIorAir) == Approx(0.0203732f).epsilon(1e-5));
    // Glass (1.5): (0.5 / 2.5)^2 = 0.04
    CHECK(fresnelF0(1.0f, 1.5f) == Approx(0.04f));
    CHECK(fresnelF0(1.333f, 1.333f) == 0.0f);
}

TEST_CASE("Schlick is F0 at normal incidence and 1 at grazing", "[optics]") {
    const float f0 = fresnelF0(kIorAir, kIorWater);
    CHECK(schlickFresnel(1.0f, f0) == Approx(f0));
    CHECK(schlickFresnel(0.0f, f0) == Approx(1.0f));
    // 60 degrees: (1 - 0.5)^5 = 0.03125; 0.0203732 + 0.9796268 * 0.03125 = 0.0509865
    CHECK(schlickFresnel(0.5f, f0) == Approx(0.0509865f).epsilon(1e-5));
    // Out-of-range cosines are clamped, not extrapolated.
    CHECK(schlickFresnel(-0.3f, f0) == Approx(1.0f));
    CHECK(schlickFresnel(1.2f, f0) == Approx(f0));
}

TEST_CASE("exact Fresnel: F0 at normal incidence, 1 at grazing, and at 45 degrees", "[optics]") {
    const float f0 = fresnelF0(kIorAir, kIorWater);
    CHECK(exactFresnel(1.0f, kIorAir, kIorWater) == Approx(f0).epsilon(1e-5));
    CHECK(exactFresnel(1.0f, kIorWater, kIorAir) == Approx(f0).epsilon(1e-5));
    CHECK(exactFresnel(0.0f, kIorAir, kIorWater) == Approx(1.0f));
    // 45 degrees from the air: cos i = 0.7071068, sin t = 0.7071068 / 1.333 = 0.5304627,
    // cos t = 0.8477083. Rs = ((0.7071068 - 1.333 * 0.8477083) / (0.7071068 + 1.1299952))^2
    // = (-0.2301932)^2 = 0.0529889; Rp = ((0.8477083 - 0.9425733) / (0.8477083 + 0.9425733))^2
    // = (-0.0529889)^2 = 0.0028078; F = (0.0529889 + 0.0028078) / 2 = 0.0278984
    CHECK(exactFresnel(cosDegrees(45.0f), kIorAir, kIorWater) == Approx(0.0278984f).epsilon(1e-4));
    // Reflectance grows monotonically with the angle from the air side.
    float previous = 0.0f;
    for (int degrees = 0; degrees <= 90; ++degrees) {
        const float f = exactFresnel(cosDegrees(static_cast<float>(degrees)), kIorAir, kIorWater);
        CHECK(f >= previous - 1e-6f);
        previous = f;
    }
}

TEST_CASE("exact Fresnel with no change of index reflects nothing, grazing included", "[optics]") {
    // water.ior = 1 (its range's lower end): no surface. The equations are 0/0 at grazing
    // incidence there; the answer is 0 at every angle, from above and below.
    for (float cosTheta : {0.0f, 1e-7f, 0.01f, 0.5f, 1.0f}) {
        CHECK(exactFresnel(cosTheta, 1.0f, 1.0f) == 0.0f);
        CHECK(std::isfinite(exactFresnel(cosTheta, 1.0f, 1.0f)));
    }
    // Either side of it the result is finite and near 0 away from grazing.
    CHECK(exactFresnel(0.0f, 1.0f, 1.0001f) == Approx(1.0f));
    CHECK(exactFresnel(0.5f, 1.0f, 1.0001f) < 1e-6f);
}

TEST_CASE("critical angle and Snell's window of water", "[optics]") {
    // asin(1 / 1.333) = asin(0.7501875) = 48.6066 degrees (48.59 is the value for n = 4/3).
    CHECK(criticalAngleDegrees(kIorWater, kIorAir) == Approx(48.6066f).epsilon(1e-5));
    CHECK(snellWindowDegrees(kIorWater, kIorAir) == Approx(97.2133f).epsilon(1e-5));
    // From the thin side there is no total internal reflection.
    CHECK(criticalAngleDegrees(kIorAir, kIorWater) == 90.0f);
}

TEST_CASE("from below, total internal reflection begins exactly at the critical angle",
          "[optics]") {
    const float critical = criticalAngleDegrees(kIorWater, kIorAir);
    // 0.01 degrees before it some light still leaves the water (F = 0.8958), just past it none.
    const float before = exactFresnel(cosDegrees(critical - 0.01f), kIorWater, kIorAir);
    CHECK(before == Approx(0.8958f).epsilon(2e-3));
    CHECK(before < 1.0f);
    CHECK(exactFresnel(cosDegrees(critical + 0.01f), kIorWater, kIorAir) == 1.0f);
    CHECK(exactFresnel(cosDegrees(60.0f), kIorWater, kIorAir) == 1.0f);
    CHECK(schlickFresnelDirectional(cosDegrees(critical - 0.01f), kIorWater, kIorAir) < 1.0f);
    CHECK(schlickFresnelDirectional(cosDegrees(critical + 0.01f), kIorWater, kIorAir) == 1.0f);
}

TEST_CASE(
    "plain Schlick from below misses total internal reflection; the directional form "
    "does not",
    "[optics]") {
    const float f0 = fresnelF0(kIorWater, kIorAir);
    // At 60 degrees under water the surface is a perfect mirror; plain Schlick says 5%.
    CHECK(schlickFresnel(0.5f, f0) == Approx(0.0509865f).epsilon(1e-5));
    CHECK(schlickFresnelDirectional(0.5f, kIorWater, kIorAir) == 1.0f);

    auto exactBelow = [](float c) { return exactFresnel(c, kIorWater, kIorAir); };
    auto exactAbove = [](float c) { return exactFresnel(c, kIorAir, kIorWater); };
    auto naiveBelow = [f0](float c) { return schlickFresnel(c, f0); };
    auto directionalBelow = [](float c) {
        return schlickFresnelDirectional(c, kIorWater, kIorAir);
    };
    auto directionalAbove = [](float c) {
        return schlickFresnelDirectional(c, kIorAir, kIorWater);
    };
    // Measured: the naive form is off by up to 0.975 from below (just past 48.6 degrees);
    // the directional form by at most 0.0592 in both directions (from above near 83.8
    // degrees, from below near 48.2: the same error, since F is the same for a ray and its
    // reversed refracted ray).
    const float naive = maxDifferenceOverAngles(naiveBelow, exactBelow);
    const float below = maxDifferenceOverAngles(directionalBelow, exactBelow);
    const float above = maxDifferenceOverAngles(directionalAbove, exactAbove);
    CHECK(naive == Approx(0.975f).margin(0.002f));
    CHECK(below == Approx(0.0592f).margin(0.001f));
    CHECK(above == Approx(0.0592f).margin(0.001f));
    // From above the directional form is plain Schlick.
    CHECK(directionalAbove(0.3f) == schlickFresnel(0.3f, fresnelF0(kIorAir, kIorWater)));
}

TEST_CASE("the textbook's curve is far from the Fresnel equations", "[optics]") {
    // clamp(theta - 0.3, 0, 1)^3 with theta in radians.
    CHECK(textbookFresnel(1.0f) == 0.0f);                      // exact: 0.0204
    CHECK(textbookFresnel(std::cos(0.8f)) == Approx(0.125f));  // (0.8 - 0.3)^3
    CHECK(textbookFresnel(std::cos(1.3f)) == Approx(1.0f));    // saturated at 74.5 degrees
    CHECK(textbookFresnel(0.0f) == Approx(1.0f));              // grazing: 1, as it should
    CHECK(textbookFresnel(std::cos(0.29f)) == 0.0f);           // no reflection below 17.2
    // Normal incidence: 0 where water reflects 2%; at 60 degrees 0.417 where the Fresnel
    // equations give 0.0597 (seven times less); at 75 degrees 1 where they give 0.212.
    const float at60 = textbookFresnel(0.5f);
    CHECK(at60 == Approx(0.4171635f).epsilon(1e-4));  // (1.0471976 - 0.3)^3
    CHECK(exactFresnel(0.5f, kIorAir, kIorWater) == Approx(0.0596909f).epsilon(1e-4));
    CHECK(at60 > 6.0f * exactFresnel(0.5f, kIorAir, kIorWater));
    CHECK(textbookFresnel(cosDegrees(75.0f)) == 1.0f);
    CHECK(exactFresnel(cosDegrees(75.0f), kIorAir, kIorWater) == Approx(0.2124f).epsilon(1e-3));
}

TEST_CASE("refraction follows Snell's law", "[optics]") {
    const glm::vec3 up(0.0f, 1.0f, 0.0f);
    // 45 degrees from the air into the water: sin t = sin 45 / 1.333 = 0.5304627,
    // cos t = 0.8477083, so the ray continues as (0.5304627, -0.8477083, 0): 32.04 degrees.
    const float s = std::sqrt(0.5f);
    const glm::vec3 t = refractDirection({s, -s, 0.0f}, up, kIorAir / kIorWater);
    CHECK(t.x == Approx(0.5304627f).epsilon(1e-5));
    CHECK(t.y == Approx(-0.8477083f).epsilon(1e-5));
    CHECK(t.z == Approx(0.0f).margin(1e-7));
    CHECK(glm::degrees(std::acos(-t.y)) == Approx(32.0367f).epsilon(1e-4));
    // Straight down: no bending.
    const glm::vec3 straight = refractDirection(-up, up, kIorAir / kIorWater);
    CHECK(glm::length(straight - (-up)) < 1e-6f);
    // From below at 60 degrees (past the critical angle): total internal reflection, zero.
    const glm::vec3 tir =
        refractDirection({std::sin(glm::radians(60.0f)), 0.5f, 0.0f}, -up, kIorWater / kIorAir);
    CHECK(glm::length(tir) == 0.0f);
    // From below at 30 degrees: sin t = 1.333 * 0.5 = 0.6665.
    const glm::vec3 out =
        refractDirection({0.5f, std::sqrt(0.75f), 0.0f}, -up, kIorWater / kIorAir);
    CHECK(out.x == Approx(0.6665f).epsilon(1e-5));
    CHECK(glm::length(out) == Approx(1.0f).epsilon(1e-6));
}

TEST_CASE("refractDirection agrees with glm::refract and keeps n1 sin i = n2 sin t", "[optics]") {
    const glm::vec3 normal = glm::normalize(glm::vec3(0.2f, 1.0f, -0.1f));
    int refracted = 0;
    int totallyReflected = 0;
    for (float eta : {kIorAir / kIorWater, kIorWater / kIorAir}) {
        for (int i = 0; i < 40; ++i) {
            for (int j = 0; j < 12; ++j) {
                const float polar = glm::radians(2.2f * static_cast<float>(i));
                const float azimuth = glm::radians(30.0f * static_cast<float>(j));
                // A direction going into the surface, polar angle from -normal.
                const glm::vec3 local(std::sin(polar) * std::cos(azimuth), -std::cos(polar),
                                      std::sin(polar) * std::sin(azimuth));
                const glm::vec3 tangent = glm::normalize(glm::cross(normal, {0.0f, 0.0f, 1.0f}));
                const glm::vec3 bitangent = glm::cross(tangent, normal);
                const glm::vec3 incident =
                    local.x * tangent + local.y * normal + local.z * bitangent;
                const glm::vec3 t = refractDirection(incident, normal, eta);
                CHECK(glm::length(t - glm::refract(incident, normal, eta)) < 1e-5f);
                if (glm::length(t) == 0.0f) {
                    ++totallyReflected;
                    continue;
                }
                ++refracted;
                const float sinI = glm::length(glm::cross(incident, normal));
                const float sinT = glm::length(glm::cross(t, normal));
                CHECK(sinT == Approx(eta * sinI).margin(1e-5));
                CHECK(glm::dot(t, normal) < 0.0f);  // it goes on through the surface
            }
        }
    }
    CHECK(refracted > 600);
    CHECK(totallyReflected > 100);
}
