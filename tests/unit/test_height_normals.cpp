// Normals from a height field (chapters/05_wave_normals/height_normals.hpp): the course paper's
// three points around the point, forward and central differences and the analytic wave normal,
// with their error orders measured on a sine wave whose normal is known, and the textbook's
// flipped z tilt shown failing.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "chapters/03_noise/fast_noise.hpp"
#include "chapters/04_sine_waves/waves.hpp"
#include "chapters/05_wave_normals/height_normals.hpp"

using namespace water;

namespace {

constexpr float kPi = 3.14159265358979f;

// atan2(|a x b|, a.b): accurate for small angles too, where acos(dot) rounds to 0 in float.
float angleBetween(glm::vec3 a, glm::vec3 b) {
    const glm::dvec3 da(a), db(b);
    return static_cast<float>(std::atan2(glm::length(glm::cross(da, db)), glm::dot(da, db)));
}

float degrees(float radians) {
    return radians * 180.0f / kPi;
}

// Least-squares slope of log(error) against log(step): the order of the error.
double fittedOrder(const std::vector<double>& steps, const std::vector<double>& errors) {
    double mx = 0.0, my = 0.0;
    for (std::size_t i = 0; i < steps.size(); ++i) {
        mx += std::log(steps[i]);
        my += std::log(errors[i]);
    }
    mx /= static_cast<double>(steps.size());
    my /= static_cast<double>(steps.size());
    double sxy = 0.0, sxx = 0.0;
    for (std::size_t i = 0; i < steps.size(); ++i) {
        sxy += (std::log(steps[i]) - mx) * (std::log(errors[i]) - my);
        sxx += (std::log(steps[i]) - mx) * (std::log(steps[i]) - mx);
    }
    return sxy / sxx;
}

// One sine wave, 0.1 sin(1 - (cos 30° x + sin 30° z)), at t = 0: wavelength 2 pi, slope up to
// 0.1. At the origin u = 1, where neither its second nor its third derivative vanishes (so
// neither estimate is accidentally exact there).
const Wave kTestWave{0.1f, 30.0f, 1.0f, 1.0f, 1.0f, 0.0f, 1};

float testHeight(float x, float z) {
    return waveHeight(kTestWave, x, z, 0.0f);
}

glm::vec3 testNormal(float x, float z) {
    return analyticWaveNormal({kTestWave}, x, z, 0.0f, 1.0f, 1.0f);
}

}  // namespace

TEST_CASE("on a plane every estimate gives the plane's upward normal", "[normals]") {
    // h = 0.5x - 0.25z: N = (-0.5, 1, 0.25) normalised, whatever the step.
    const HeightField plane = [](float x, float z) { return 0.5f * x - 0.25f * z; };
    const glm::vec3 expected = glm::normalize(glm::vec3(-0.5f, 1.0f, 0.25f));
    for (float step : {0.01f, 0.3f, 2.0f}) {
        const glm::vec3 three = threePointNormal(plane, 0.7f, -1.2f, step);
        const glm::vec3 forward = forwardNormal(plane, 0.7f, -1.2f, step);
        const glm::vec3 central = centralNormal(plane, 0.7f, -1.2f, step);
        CHECK(glm::length(three - expected) < 1e-5f);
        CHECK(glm::length(forward - expected) < 1e-5f);
        CHECK(glm::length(central - expected) < 1e-5f);
        CHECK(three.y > 0.0f);    // cross(A - B, C - B) points up
        CHECK(forward.y > 0.0f);  // cross(B, T) points up
    }
    // Different steps per axis change nothing on a plane either.
    CHECK(glm::length(threePointNormal(plane, 0, 0, glm::vec2(0.1f, 0.4f)) - expected) < 1e-5f);
    CHECK(glm::length(forwardNormal(plane, 0, 0, glm::vec2(0.1f, 0.4f)) - expected) < 1e-5f);
}

TEST_CASE("three-point by hand: the triangle A = (x, z+e), B = (x-e, z-e), C = (x+e, z-e)",
          "[normals]") {
    // h = x^2 + 3z at (1, 0), e = 0.5: hA = h(1, 0.5) = 2.5, hB = h(0.5, -0.5) = -1.25,
    // hC = h(1.5, -0.5) = 0.75. A - B = (0.5, 3.75, 1), C - B = (1, 2, 0):
    // cross = (3.75*0 - 1*2, 1*1 - 0.5*0, 0.5*2 - 3.75*1) = (-2, 1, -2.75). The x slope (2) is
    // exact for a parabola; the z slope (3) is 0.25 low: h_xx e^2/2 over 2e, the curvature in x
    // that the triangle's sloping base reads as tilt in z.
    const HeightField h = [](float x, float z) { return x * x + 3.0f * z; };
    const glm::vec3 n = threePointNormal(h, 1.0f, 0.0f, 0.5f);
    CHECK(glm::length(n - glm::normalize(glm::vec3(-2.0f, 1.0f, -2.75f))) < 1e-6f);
}

TEST_CASE("forward by hand: cross(B, T) = (-dhx/e, 1, -dhz/e) normalised", "[normals]") {
    // h = x^2 + 3z at (1, 0), e = 0.5: dhx = 1.5^2 - 1 = 1.25, dhz = 1.5.
    // T = (0.5, 1.25, 0), B = (0, 1.5, 0.5): cross(B, T) = (-0.625, 0.25, -0.75)
    // = 0.25 * (-2.5, 1, -3).
    const HeightField h = [](float x, float z) { return x * x + 3.0f * z; };
    const glm::vec3 n = forwardNormal(h, 1.0f, 0.0f, 0.5f);
    CHECK(glm::length(n - glm::normalize(glm::vec3(-2.5f, 1.0f, -3.0f))) < 1e-6f);
    // Central: slope x (1.5^2 - 0.5^2)/1 = 2 (exact for a parabola), z 3.
    const glm::vec3 c = centralNormal(h, 1.0f, 0.0f, 0.5f);
    CHECK(glm::length(c - glm::normalize(glm::vec3(-2.0f, 1.0f, -3.0f))) < 1e-6f);
}

TEST_CASE("analytic wave normal: by hand, and against tiny central differences", "[normals]") {
    // h = A sin(phi t - k x): dh/dx = -A k cos(phi t - k x); at x = t = 0, N ~ (A k, 1, 0).
    const Wave alongX{0.2f, 0.0f, 3.0f, 1.0f, 0.0f, 0.0f, 1};
    CHECK(glm::length(analyticWaveNormal({alongX}, 0, 0, 0, 1, 1) -
                      glm::normalize(glm::vec3(0.6f, 1.0f, 0.0f))) < 1e-6f);
    // heightScale and scale multiply the slope: 0.5 * 2 * 0.6 = 0.6 again with A k = 0.6.
    const Wave slower{0.2f, 0.0f, 1.5f, 1.0f, 0.0f, 0.0f, 1};
    CHECK(glm::length(analyticWaveNormal({slower}, 0, 0, 0, 1.0f, 2.0f) -
                      glm::normalize(glm::vec3(0.6f, 1.0f, 0.0f))) < 1e-6f);
    // A flat crest: W3 at its crest (t - x = pi/2) has zero slope.
    CHECK(glm::length(analyticWaveNormal({paperWaves()[2]}, 0, 0, kPi / 2, 1, 1) -
                      glm::vec3(0, 1, 0)) < 1e-6f);

    // The course paper's sum, heights scaled 0.3 and x' = 1.7 x: matches a fine central difference.
    const std::vector<Wave> paper = paperWaves();
    const float heightScale = 0.3f, scale = 1.7f;
    for (float x : {-2.0f, 0.1f, 1.3f}) {
        for (float z : {-0.7f, 0.9f}) {
            const float t = 2.1f;
            const HeightField h = [&](float px, float pz) {
                return heightScale * waveSum(paper, scale * px, scale * pz, t);
            };
            const float err = angleBetween(centralNormal(h, x, z, 1e-2f),
                                           analyticWaveNormal(paper, x, z, t, heightScale, scale));
            INFO("x " << x << " z " << z << ": " << degrees(err) << " degrees");
            CHECK(degrees(err) < 0.01f);
        }
    }
}

TEST_CASE("error orders on a sine wave: three-point and forward about 1, central about 2",
          "[normals]") {
    // Steps lambda/16, lambda/32, lambda/64 (lambda = 2 pi). Coarser steps are outside the
    // asymptotic range: at lambda/2 the central stencil spans a whole wavelength and sees no
    // slope at all (its error is the whole tilt). At the chapter's one-texel step (8 m / 256
    // texels) e is about lambda/200.
    const double lambda = 2.0 * kPi;
    std::vector<double> steps, threeErrors, forwardErrors, centralErrors;
    for (double divisor : {16.0, 32.0, 64.0}) {
        const float e = static_cast<float>(lambda / divisor);
        steps.push_back(e);
        threeErrors.push_back(
            angleBetween(threePointNormal(testHeight, 0, 0, e), testNormal(0, 0)));
        forwardErrors.push_back(angleBetween(forwardNormal(testHeight, 0, 0, e), testNormal(0, 0)));
        centralErrors.push_back(angleBetween(centralNormal(testHeight, 0, 0, e), testNormal(0, 0)));
    }
    const double threeOrder = fittedOrder(steps, threeErrors);
    const double forwardOrder = fittedOrder(steps, forwardErrors);
    const double centralOrder = fittedOrder(steps, centralErrors);
    INFO("three-point errors " << threeErrors[0] << ", " << threeErrors[1] << ", " << threeErrors[2]
                               << " rad: order " << threeOrder);
    INFO("forward errors " << forwardErrors[0] << ", " << forwardErrors[1] << ", "
                           << forwardErrors[2] << " rad: order " << forwardOrder);
    INFO("central errors " << centralErrors[0] << ", " << centralErrors[1] << ", "
                           << centralErrors[2] << " rad: order " << centralOrder);
    CHECK(threeOrder == Approx(1.0).margin(0.25));
    CHECK(forwardOrder == Approx(1.0).margin(0.25));
    CHECK(centralOrder == Approx(2.0).margin(0.25));
    // And central is the better estimate at every step.
    for (std::size_t i = 0; i < steps.size(); ++i) {
        CHECK(centralErrors[i] < threeErrors[i]);
        CHECK(centralErrors[i] < forwardErrors[i]);
    }
}

TEST_CASE("three-point: the z slope centred on the point, the x slope a step behind it",
          "[normals]") {
    const float e = 0.4f;
    for (float x : {-1.0f, 0.5f}) {
        const float z = 0.2f;
        const glm::vec3 three = threePointNormal(testHeight, x, z, e);
        // The x slope is (hC - hB)/2e: the central one at (x, z - e).
        const glm::vec3 behind = centralNormal(testHeight, x, z - e, e);
        CHECK(three.x / three.y == Approx(behind.x / behind.y).margin(2e-6));
        // The z slope is (hA - (hB + hC)/2)/2e.
        const float hA = testHeight(x, z + e);
        const float hBC = 0.5f * (testHeight(x - e, z - e) + testHeight(x + e, z - e));
        CHECK(-three.z / three.y == Approx((hA - hBC) / (2.0f * e)).margin(2e-6));
    }
    // On a wave along z the triangle is the central estimate exactly: its base is level.
    const Wave alongZ{0.1f, 90.0f, 1.0f, 1.0f, 1.0f, 0.0f, 1};
    const HeightField hz = [&](float x, float z) { return waveHeight(alongZ, x, z, 0.0f); };
    CHECK(glm::length(threePointNormal(hz, 0.3f, 0.7f, e) - centralNormal(hz, 0.3f, 0.7f, e)) <
          2e-6f);
    // On a wave along x its x slope is central, but its z slope is not 0: the wave's curvature
    // between B and C reads as a tilt towards z, the stencil's own first-order error.
    const Wave alongX{0.1f, 0.0f, 1.0f, 1.0f, 1.0f, 0.0f, 1};
    const HeightField hx = [&](float x, float z) { return waveHeight(alongX, x, z, 0.0f); };
    const glm::vec3 three = threePointNormal(hx, 0.0f, 0.3f, e);
    const glm::vec3 central = centralNormal(hx, 0.0f, 0.3f, e);
    CHECK(three.x / three.y == Approx(central.x / central.y).margin(2e-6));
    CHECK(std::abs(central.z) < 1e-6f);
    CHECK(std::abs(three.z / three.y) > 1e-3f);
}

TEST_CASE("forward is the central estimate shifted half a step", "[normals]") {
    const float e = 0.4f;
    // A wave along x: the forward normal at x is the central normal (half step) at x + e/2.
    const Wave alongX{0.1f, 0.0f, 1.0f, 1.0f, 1.0f, 0.0f, 1};
    const HeightField h = [&](float x, float z) { return waveHeight(alongX, x, z, 0.0f); };
    for (float x : {-1.0f, 0.0f, 0.8f}) {
        const glm::vec3 forward = forwardNormal(h, x, 0.3f, e);
        CHECK(glm::length(forward - centralNormal(h, x + e / 2, 0.3f, e / 2)) < 2e-6f);
        // Not the same as the central estimate at the point itself.
        CHECK(glm::length(forward - centralNormal(h, x, 0.3f, e / 2)) > 1e-3f);
    }
    // In general, per axis: the x tilt comes from x + e/2, the z tilt from z + e/2.
    for (float x : {-1.0f, 0.5f}) {
        const float z = 0.2f;
        const glm::vec3 forward = forwardNormal(testHeight, x, z, e);
        const glm::vec3 atX = centralNormal(testHeight, x + e / 2, z, e / 2);
        const glm::vec3 atZ = centralNormal(testHeight, x, z + e / 2, e / 2);
        CHECK(forward.x / forward.y == Approx(atX.x / atX.y).margin(2e-6));
        CHECK(forward.z / forward.y == Approx(atZ.z / atZ.y).margin(2e-6));
    }
}

TEST_CASE("the textbook's flipped z tilt fails on a wave travelling along z", "[normals]") {
    // h = 0.1 sin(t - 2z) (theta = 90°): dh/dz = -0.2 cos(t - 2z), up to 11° of tilt.
    const Wave alongZ{0.1f, 90.0f, 2.0f, 1.0f, 0.0f, 0.0f, 1};
    const HeightField h = [&](float x, float z) { return waveHeight(alongZ, x, z, 0.0f); };
    const auto flippedZ = [](glm::vec3 n) { return glm::vec3(n.x, n.y, -n.z); };
    const float x = 0.3f, z = 0.1f;  // u = -0.2: nearly the steepest slope
    const glm::vec3 exact = analyticWaveNormal({alongZ}, x, z, 0.0f, 1.0f, 1.0f);
    const glm::vec3 estimate = threePointNormal(h, x, z, 0.01f);
    CHECK(degrees(angleBetween(estimate, exact)) < 0.1f);
    // The flipped normal tilts the other way: twice the tilt wrong (about 22°).
    CHECK(degrees(angleBetween(flippedZ(estimate), exact)) > 20.0f);
    // On a wave along x the flip changes nothing, so a test on such a wave cannot see the bug.
    const Wave alongX{0.1f, 0.0f, 2.0f, 1.0f, 0.0f, 0.0f, 1};
    const HeightField hx = [&](float px, float pz) { return waveHeight(alongX, px, pz, 0.0f); };
    const glm::vec3 nx = threePointNormal(hx, x, z, 0.01f);
    CHECK(degrees(angleBetween(flippedZ(nx), analyticWaveNormal({alongX}, x, z, 0, 1, 1))) < 0.1f);
}

TEST_CASE("normals of a height volume approach the analytic wave normal", "[normals][volume]") {
    // Waves only (weight 1), snapped to tile, 64^2 texels over 8 m: the volume twins, at the
    // volume's time slice, agree with the analytic normal; central better than the other two.
    const NoiseVolume turbulence = turbulenceVolume(NoiseSize{64, 64, 16}, 1, 4);
    const WaveVolumeParams params{8.0f, 1.0f, 1.0f};
    std::vector<Wave> waves;
    for (const Wave& w : paperWaves()) {
        waves.push_back(snapToTile(w, params.poolWidth, params.scale).wave);
    }
    NoiseVolume volume;
    fillWaveVolume(turbulence, waves, params, volume);
    const float height = 0.5f;
    const int k = 5;
    const HeightVolume field{&volume, params.poolWidth, height, waveVolumeMean(waves, params, 0.0f),
                             (static_cast<float>(k) + 0.5f) / 16.0f};
    const float heightScale = waveVolumeHeightScale(waves, params, height);
    float worstThree = 0.0f, worstForward = 0.0f, worstCentral = 0.0f;
    for (int n = 0; n < 50; ++n) {
        // Points on texel centres so linear filtering adds no error of its own.
        const float x = texelCentreToPool((n * 13) % 64, 64, 8.0f);
        const float z = texelCentreToPool((n * 29) % 64, 64, 8.0f);
        const glm::vec3 exact =
            analyticWaveNormal(waves, x, z, sliceTime(k, 16), heightScale, 1.0f);
        worstThree =
            std::max(worstThree, angleBetween(volumeThreePointNormal(field, x, z, 1), exact));
        worstForward =
            std::max(worstForward, angleBetween(volumeForwardNormal(field, x, z, 1), exact));
        worstCentral =
            std::max(worstCentral, angleBetween(volumeCentralNormal(field, x, z, 1), exact));
    }
    INFO("worst three-point " << degrees(worstThree) << "°, forward " << degrees(worstForward)
                              << "°, central " << degrees(worstCentral) << "°");
    CHECK(degrees(worstCentral) < 0.2f);
    CHECK(worstCentral < 0.5f * worstThree);
    CHECK(worstCentral < 0.5f * worstForward);
    // One texel over 8 m / 64 texels.
    CHECK(volumeWorldStep(field, 1.0f).x == Approx(0.125f));
    CHECK(volumeWorldStep(field, 2.0f).y == Approx(0.25f));
    // Height at a texel centre: heightScale * (value - mean).
    CHECK(volumeHeight(field, texelCentreToPool(3, 64, 8), texelCentreToPool(7, 64, 8)) ==
          Approx(height * (volume.at(3, 7, k) - field.mean)).margin(1e-6));
}
