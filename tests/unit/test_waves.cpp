// The sine waves of chapter 04 (chapters/04_sine_waves/waves.hpp): the course paper's three waves
// read exactly, ranges and means computed from the parameters, periods, tiling, and the height
// volume against its literal reference (tests/waves_reference.hpp).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "chapters/03_noise/fast_noise.hpp"
#include "chapters/04_sine_waves/waves.hpp"
#include "tests/waves_reference.hpp"

using namespace water;

namespace {

constexpr float kPi = 3.14159265358979f;

Wave makeWave(float a, float theta, float omega, float phi, float c, float b, int p) {
    return Wave{a, theta, omega, phi, c, b, p};
}

// Largest |a - b| between two z slices of a volume.
float sliceDifference(const NoiseVolume& v, int k0, int k1) {
    float d = 0.0f;
    for (int j = 0; j < v.height; ++j) {
        for (int i = 0; i < v.width; ++i) {
            d = std::max(d, std::abs(v.at(i, j, k0) - v.at(i, j, k1)));
        }
    }
    return d;
}

// The smallest and the biggest difference between neighbouring slices inside the volume
// (k and k + 1, not D-1 and 0).
struct Steps {
    float smallest = 1e30f, largest = 0.0f;
};
Steps neighbourSteps(const NoiseVolume& v) {
    Steps s;
    for (int k = 0; k + 1 < v.depth; ++k) {
        const float d = sliceDifference(v, k, k + 1);
        s.smallest = std::min(s.smallest, d);
        s.largest = std::max(s.largest, d);
    }
    return s;
}

}  // namespace

TEST_CASE("the course paper's waves read exactly: crests, troughs and sampled values", "[waves]") {
    const std::vector<Wave> paper = paperWaves();
    REQUIRE(paper.size() == 3);
    const Wave &w1 = paper[0], &w2 = paper[1], &w3 = paper[2];
    // W1 = 0.1 sin^2(t - 0.707x - 0.707z): at the origin sin^2(pi/2) = 1 at t = pi/2, 0 at t = 0.
    CHECK(waveHeight(w1, 0, 0, kPi / 2) == Approx(0.1f).margin(1e-6));
    CHECK(waveHeight(w1, 0, 0, 0) == Approx(0.0f).margin(1e-7));
    // W2 = 0.05 sin(t - 0.866x - 0.5z + 1): sin(1) = 0.841471 at the origin, 0 at t = -1.
    CHECK(waveHeight(w2, 0, 0, 0) == Approx(0.05f * 0.841471f).margin(1e-6));
    CHECK(waveHeight(w2, 0, 0, -1) == Approx(0.0f).margin(1e-7));
    // W3 = 0.05 (sin(t - x) + 2)^3: crest 0.05*27 = 1.35, trough 0.05*1 = 0.05.
    CHECK(waveHeight(w3, 0, 0, kPi / 2) == Approx(1.35f).margin(1e-6));
    CHECK(waveHeight(w3, kPi / 2, 0, 0) == Approx(0.05f).margin(1e-6));
    // Off-axis points: W1(1, 0, 0) = 0.1 sin^2(-0.707107) = 0.0422028;
    // W2(2, 1, 0.5) = 0.05 sin(0.5 - 1.732051 - 0.5 + 1) = -0.0334198;
    // W3(1, 0, 3) = 0.05 (sin 2 + 2)^3 = 1.231216.
    CHECK(waveHeight(w1, 1, 0, 0) == Approx(0.0422028f).margin(1e-6));
    CHECK(waveHeight(w2, 2, 1, 0.5f) == Approx(-0.0334198f).margin(1e-6));
    CHECK(waveHeight(w3, 1, 0, 3) == Approx(1.231216f).margin(1e-6));
    // The sum at (0.5, -1, 2): 0.0502641 + W2 + W3 = 1.400612.
    CHECK(waveSum(paper, 0.5f, -1, 2) == Approx(1.400612f).margin(2e-6));
    CHECK(waveSum({}, 0.5f, -1, 2) == 0.0f);
    // The phase: u = t - omega (cos theta x + sin theta z) + c = 2 - 0.866*2 - 0.5*1 + 1.
    CHECK(wavePhase(w2, 2, 1, 2) == Approx(2.0f - 1.7320508f - 0.5f + 1.0f).margin(1e-6));
}

TEST_CASE("crests travel along theta at speed phi / omega", "[waves]") {
    const Wave w = makeWave(0.3f, 30.0f, 2.0f, 3.0f, 0.4f, 0.0f, 1);
    const float c = std::cos(30.0f * kPi / 180.0f), s = std::sin(30.0f * kPi / 180.0f);
    for (float d : {0.25f, 1.0f, 2.5f}) {
        // Moving d along theta while time runs d * omega / phi keeps u fixed.
        const float t = 0.7f + d * 2.0f / 3.0f;
        CHECK(waveHeight(w, 0.2f + d * c, -0.1f + d * s, t) ==
              Approx(waveHeight(w, 0.2f, -0.1f, 0.7f)).margin(1e-5));
        // Across theta (perpendicular) the wave does not change at all.
        CHECK(waveHeight(w, 0.2f - d * s, -0.1f + d * c, 0.7f) ==
              Approx(waveHeight(w, 0.2f, -0.1f, 0.7f)).margin(1e-5));
    }
}

TEST_CASE(
    "the course paper's ranges come from the parameters: W1 [0,0.1], W2 [-0.05,0.05], "
    "W3 [0.05,1.35], sum [0,1.5]",
    "[waves]") {
    const std::vector<Wave> paper = paperWaves();
    const WaveRange r1 = waveRange(paper[0]), r2 = waveRange(paper[1]), r3 = waveRange(paper[2]);
    CHECK(r1.min == Approx(0.0f).margin(1e-7));
    CHECK(r1.max == Approx(0.1f));
    CHECK(r2.min == Approx(-0.05f));
    CHECK(r2.max == Approx(0.05f));
    CHECK(r3.min == Approx(0.05f));
    CHECK(r3.max == Approx(1.35f));
    const WaveRange sum = waveSumRange(paper);
    CHECK(sum.min == Approx(0.0f).margin(1e-7));
    CHECK(sum.max == Approx(1.5f));
}

TEST_CASE("waveRange holds for even and odd p, negative A, b inside and outside [-1,1]",
          "[waves]") {
    struct Case {
        Wave wave;
        float min, max;
    };
    const Case cases[] = {
        // b = 0.5, p = 2: y in [-0.5, 1.5], y^2 in [0, 2.25].
        {makeWave(1, 0, 1, 1, 0, 0.5f, 2), 0.0f, 2.25f},
        // b = -3, p = 2, A = -0.5: y in [-4, -2], y^2 in [4, 16], times -0.5: [-8, -2].
        {makeWave(-0.5f, 0, 1, 1, 0, -3.0f, 2), -8.0f, -2.0f},
        // b = -0.5, p = 3: y^3 in [-3.375, 0.125].
        {makeWave(1, 0, 1, 1, 0, -0.5f, 3), -3.375f, 0.125f},
        // A = -2, b = 0, p = 1: [-2, 2].
        {makeWave(-2, 0, 1, 1, 0, 0, 1), -2.0f, 2.0f},
        // A = -1, b = 1, p = 4: y in [0, 2], y^4 in [0, 16]: [-16, 0].
        {makeWave(-1, 0, 1, 1, 0, 1.0f, 4), -16.0f, 0.0f},
        // b = 2.5, p = 2, A = 0.1: y in [1.5, 3.5]: [0.225, 1.225].
        {makeWave(0.1f, 0, 1, 1, 0, 2.5f, 2), 0.225f, 1.225f},
    };
    for (const Case& c : cases) {
        INFO("A " << c.wave.amplitude << " b " << c.wave.bias << " p " << c.wave.exponent);
        const WaveRange r = waveRange(c.wave);
        CHECK(r.min == Approx(c.min).margin(1e-6));
        CHECK(r.max == Approx(c.max).margin(1e-6));
        // Dense samples of one period stay inside and reach both ends.
        float lo = 1e30f, hi = -1e30f;
        for (int n = 0; n < 4000; ++n) {
            const float v = waveHeight(c.wave, 0, 0, 2.0f * kPi * static_cast<float>(n) / 4000.0f);
            lo = std::min(lo, v);
            hi = std::max(hi, v);
        }
        CHECK(lo >= r.min - 1e-5f);
        CHECK(hi <= r.max + 1e-5f);
        CHECK(lo == Approx(r.min).margin(1e-3));
        CHECK(hi == Approx(r.max).margin(1e-3));
    }
}

TEST_CASE("means: W1 0.05, W2 0, W3 0.55, analytic against a numeric average", "[waves]") {
    const std::vector<Wave> paper = paperWaves();
    // E[sin^2] = 1/2; E[(s + 2)^3] = 8 + 6 E[s^2] = 11.
    CHECK(waveMean(paper[0]) == Approx(0.05f));
    CHECK(waveMean(paper[1]) == Approx(0.0f).margin(1e-7));
    CHECK(waveMean(paper[2]) == Approx(0.55f));
    CHECK(waveSumMean(paper) == Approx(0.6f));
    // E[(s + b)^4] = b^4 + 6 b^2 E[s^2] + E[s^4] = b^4 + 3 b^2 + 3/8; b = 0.7: 0.2401 + 1.47 +
    // 0.375.
    CHECK(waveMean(makeWave(1, 0, 1, 1, 0, 0.7f, 4)) == Approx(2.0851f));

    const Wave others[] = {makeWave(0.3f, 10, 1, 1, 0.2f, 0.7f, 4),
                           makeWave(-0.2f, 80, 2, 2, 1.0f, -1.5f, 5),
                           makeWave(0.05f, 0, 1, 3, 0, 0.0f, 6), makeWave(1, 0, 1, 1, 0, 0, 1)};
    for (const Wave& w : others) {
        double sum = 0.0;
        const int n = 10000;
        const float period = waveTimePeriod(w);
        for (int i = 0; i < n; ++i) {
            sum += waveHeight(w, 0.3f, -0.2f, period * static_cast<float>(i) / n);
        }
        INFO("b " << w.bias << " p " << w.exponent);
        CHECK(waveMean(w) == Approx(sum / n).margin(1e-5));
    }
}

TEST_CASE("every paper wave repeats in t every 2 pi, W1 every pi; W1's wavelength is pi",
          "[waves]") {
    const std::vector<Wave> paper = paperWaves();
    for (const Wave& w : paper) {
        CHECK(waveTimePeriod(w) == Approx(w.exponent == 2 ? kPi : 2 * kPi));
        for (float x : {-1.0f, 0.3f, 2.0f}) {
            for (float t : {0.0f, 0.9f, 4.0f}) {
                CHECK(waveHeight(w, x, 0.5f, t + 2 * kPi) ==
                      Approx(waveHeight(w, x, 0.5f, t)).margin(1e-5));
            }
        }
    }
    // W1 = 0.1 sin^2 repeats after pi, W2 and W3 only after 2 pi (after pi W2 changes sign).
    CHECK(waveHeight(paper[0], 0.3f, 0.5f, 0.9f + kPi) ==
          Approx(waveHeight(paper[0], 0.3f, 0.5f, 0.9f)).margin(1e-6));
    CHECK(waveHeight(paper[1], 0.3f, 0.5f, 0.9f + kPi) ==
          Approx(-waveHeight(paper[1], 0.3f, 0.5f, 0.9f)).margin(1e-6));
    CHECK(std::abs(waveHeight(paper[2], 0.3f, 0.5f, 0.9f + kPi) -
                   waveHeight(paper[2], 0.3f, 0.5f, 0.9f)) > 0.1f);
    // Wavelength: W1 pi (half of sin's 2 pi), W2 and W3 2 pi; one wavelength along theta = 45°.
    CHECK(waveWavelength(paper[0]) == Approx(kPi));
    CHECK(waveWavelength(paper[1]) == Approx(2 * kPi));
    const float d = kPi / std::sqrt(2.0f);
    CHECK(waveHeight(paper[0], 0.4f + d, 0.1f + d, 1.0f) ==
          Approx(waveHeight(paper[0], 0.4f, 0.1f, 1.0f)).margin(1e-6));
    CHECK(std::abs(waveHeight(paper[0], 0.4f + d / 2, 0.1f + d / 2, 1.0f) -
                   waveHeight(paper[0], 0.4f, 0.1f, 1.0f)) > 0.01f);
}

TEST_CASE("presets: paper first, each valid, looked up by name", "[waves]") {
    const auto& names = wavePresetNames();
    REQUIRE(names.size() >= 3);
    CHECK(names.front() == "paper");
    for (const std::string& name : names) {
        const std::vector<Wave> waves = wavePreset(name);
        INFO(name);
        CHECK_FALSE(waves.empty());
        CHECK(waves.size() <= static_cast<std::size_t>(kMaxWaves));
        CHECK_NOTHROW(checkWaves(waves));
        // Every preset loops in time as it is (integer phi).
        for (const Wave& w : waves) {
            CHECK(snapTimeFrequency(w.timeFrequency) == w.timeFrequency);
        }
    }
    CHECK(wavePreset("paper")[2].exponent == 3);
    CHECK(wavePreset("calm").size() != wavePreset("choppy").size());
    // Calm is lower and longer than choppy.
    CHECK(waveSumRange(calmWaves()).max - waveSumRange(calmWaves()).min <
          waveSumRange(choppyWaves()).max - waveSumRange(choppyWaves()).min);
    CHECK_THROWS_WITH(wavePreset("stormy"), Catch::Contains("paper|calm|choppy|pool"));
}

TEST_CASE("checkWave refuses exponents below 1 and non-finite values", "[waves]") {
    CHECK_NOTHROW(checkWave(makeWave(1, 0, 1, 1, 0, -3.0f, 1)));
    CHECK_THROWS_WITH(checkWave(makeWave(1, 0, 1, 1, 0, 0, 0)), Catch::Contains("exponent 0"));
    CHECK_THROWS_WITH(checkWave(makeWave(1, 0, 1, 1, 0, 0, -2)), Catch::Contains("exponent -2"));
    CHECK_THROWS_WITH(checkWave(makeWave(std::nanf(""), 0, 1, 1, 0, 0, 1)),
                      Catch::Contains("amplitude"));
    CHECK_THROWS_WITH(checkWaves(std::vector<Wave>(9, makeWave(1, 0, 1, 1, 0, 0, 1))),
                      Catch::Contains("at most 8"));
}

TEST_CASE(
    "snapToTile: the course paper's W2 (ratio sqrt 3) tiles over the pool only after snapping",
    "[waves]") {
    const float L = 8.0f, scale = 1.0f;
    const Wave w2 = paperWaves()[1];
    // A height at pool point (x, z) metres.
    auto at = [&](const Wave& w, float x, float z) {
        return waveHeight(w, scale * x, scale * z, 0.7f);
    };
    float seamBefore = 0.0f, seamAfter = 0.0f;
    const TiledWave tiled = snapToTile(w2, L, scale);
    for (float p = -4.0f; p <= 4.0f; p += 0.5f) {
        for (float q : {-3.0f, 0.0f, 1.5f}) {
            seamBefore = std::max(seamBefore, std::abs(at(w2, p + L, q) - at(w2, p, q)));
            seamBefore = std::max(seamBefore, std::abs(at(w2, q, p + L) - at(w2, q, p)));
            seamAfter =
                std::max(seamAfter, std::abs(at(tiled.wave, p + L, q) - at(tiled.wave, p, q)));
            seamAfter =
                std::max(seamAfter, std::abs(at(tiled.wave, q, p + L) - at(tiled.wave, q, p)));
        }
    }
    CHECK(seamBefore > 0.02f);  // of W2's amplitude 0.05
    CHECK(seamAfter < 1e-5f);
    // k L / 2 pi = (0.866, 0.5) * 8 / 2 pi = (1.10, 0.64): one cycle on each axis, 45°,
    // omega = 2 pi sqrt 2 / 8.
    CHECK(tiled.cyclesX == 1);
    CHECK(tiled.cyclesZ == 1);
    CHECK(tiled.wave.directionDegrees == Approx(45.0f));
    CHECK(tiled.wave.spatialFrequency == Approx(2 * kPi * std::sqrt(2.0f) / 8));
    // The other parameters stay.
    CHECK(tiled.wave.amplitude == w2.amplitude);
    CHECK(tiled.wave.phase == w2.phase);
    CHECK(tiled.wave.exponent == w2.exponent);

    // W3 along x: 8 / 2 pi = 1.27 cycles -> 1, omega = 2 pi / 8. With scale 2: 2.55 -> 3.
    const TiledWave w3 = snapToTile(paperWaves()[2], L, 1.0f);
    CHECK(w3.cyclesX == 1);
    CHECK(w3.cyclesZ == 0);
    CHECK(w3.wave.directionDegrees == Approx(0.0f).margin(1e-6));
    CHECK(w3.wave.spatialFrequency == Approx(2 * kPi / 8));
    CHECK(snapToTile(paperWaves()[2], L, 2.0f).cyclesX == 3);
    // Directions come back in [0, 360): a wave towards -z.
    const TiledWave south = snapToTile(makeWave(1, 270, 2, 1, 0, 0, 1), L, 1.0f);
    CHECK(south.cyclesZ == -3);
    CHECK(south.wave.directionDegrees == Approx(270.0f));
}

TEST_CASE("snapToTile never makes a moving wave flat; snapTimeFrequency gives integers",
          "[waves]") {
    // omega = 0.1 at 30°: 0.11 and 0.06 cycles would both round to 0; one cycle along x.
    const TiledWave longWave = snapToTile(makeWave(1, 30, 0.1f, 1, 0, 0, 1), 8.0f, 1.0f);
    CHECK(longWave.cyclesX == 1);
    CHECK(longWave.cyclesZ == 0);
    CHECK(longWave.wave.spatialFrequency > 0.0f);
    const TiledWave towardsMinusZ = snapToTile(makeWave(1, 250, 0.1f, 1, 0, 0, 1), 8.0f, 1.0f);
    CHECK(towardsMinusZ.cyclesX == 0);
    CHECK(towardsMinusZ.cyclesZ == -1);
    const TiledWave still = snapToTile(makeWave(1, 30, 0.0f, 1, 0, 0, 1), 8.0f, 1.0f);
    CHECK(still.cyclesX == 0);
    CHECK(still.cyclesZ == 0);
    CHECK(still.wave.spatialFrequency == 0.0f);
    CHECK_THROWS(snapToTile(paperWaves()[0], 0.0f, 1.0f));
    CHECK_THROWS(snapToTile(paperWaves()[0], 8.0f, -1.0f));

    CHECK(snapTimeFrequency(1.0f) == 1.0f);
    CHECK(snapTimeFrequency(1.4f) == 1.0f);
    CHECK(snapTimeFrequency(1.6f) == 2.0f);
    CHECK(snapTimeFrequency(0.2f) == 1.0f);
    CHECK(snapTimeFrequency(-0.3f) == -1.0f);
    CHECK(snapTimeFrequency(-2.7f) == -3.0f);
    CHECK(snapTimeFrequency(0.0f) == 0.0f);
}

TEST_CASE("volume coordinates: texel centres across the pool, slice times", "[waves]") {
    // 4 texels over 8 m: centres at -3, -1, 1, 3.
    CHECK(texelCentreToPool(0, 4, 8.0f) == Approx(-3.0f));
    CHECK(texelCentreToPool(3, 4, 8.0f) == Approx(3.0f));
    CHECK(sliceTime(0, 16) == 0.0f);
    CHECK(sliceTime(4, 16) == Approx(kPi / 2));
    // Slice k's centre (k + 0.5)/D is where time k/D * 2 pi sits; it wraps after 2 pi.
    CHECK(waveVolumeSliceCoordinate(sliceTime(5, 16), 16) == Approx(5.5f / 16));
    CHECK(waveVolumeSliceCoordinate(sliceTime(5, 16) + 2 * kPi, 16) == Approx(5.5f / 16));
    CHECK(waveVolumeSliceCoordinate(sliceTime(15, 16) + 0.5f / 16 * 2 * kPi, 16) ==
          Approx(0.0f).margin(1e-6));
}

TEST_CASE("fillWaveVolume agrees with the literal reference within 1e-5", "[waves][volume]") {
    const NoiseVolume turbulence = turbulenceVolume(NoiseSize{32, 16, 32}, 7, 8);
    const WaveVolumeParams params{8.0f, 1.3f, 0.6f};
    for (const std::string& preset : wavePresetNames()) {
        const std::vector<Wave> waves = wavePreset(preset);
        NoiseVolume fast;
        fillWaveVolume(turbulence, waves, params, fast);
        const NoiseVolume ref = reference::waveVolume(turbulence, waves, params);
        REQUIRE(fast.size().width == 32);
        REQUIRE(fast.size().height == 16);
        REQUIRE(fast.size().depth == 32);
        REQUIRE(fast.values.size() == ref.values.size());
        float worst = 0.0f;
        for (std::size_t i = 0; i < ref.values.size(); ++i) {
            worst = std::max(worst, std::abs(fast.values[i] - ref.values[i]));
        }
        INFO(preset << ": largest difference " << worst);
        CHECK(worst < 1e-5f);
        // The straightforward per-texel version in common/ says the same.
        for (int n = 0; n < 200; ++n) {
            const int i = (n * 7) % 32, j = (n * 5) % 16, k = (n * 11) % 32;
            CHECK(waveVolumeTexel(turbulence, waves, params, i, j, k) ==
                  Approx(ref.at(i, j, k)).margin(1e-5));
        }
    }
}

TEST_CASE("fillWaveVolume: weight 0 and 1, in place, threads, reused storage", "[waves][volume]") {
    const NoiseVolume turbulence = turbulenceVolume(NoiseSize{16, 16, 16}, 3, 4);
    const std::vector<Wave> paper = paperWaves();
    NoiseVolume out;
    fillWaveVolume(turbulence, paper, WaveVolumeParams{8.0f, 1.0f, 0.0f}, out);
    CHECK(out.values == turbulence.values);
    fillWaveVolume(turbulence, paper, WaveVolumeParams{8.0f, 1.0f, 1.0f}, out);
    // Waves only: the normalised sum, (sum - 0)/1.5 at texel (0, 0, 0).
    const float x0 = texelCentreToPool(0, 16, 8.0f);
    CHECK(out.at(0, 0, 0) == Approx(waveSum(paper, x0, x0, 0.0f) / 1.5f).margin(1e-6));
    CHECK(*std::min_element(out.values.begin(), out.values.end()) >= 0.0f);
    CHECK(*std::max_element(out.values.begin(), out.values.end()) <= 1.0f);

    const WaveVolumeParams half{8.0f, 1.0f, 0.5f};
    NoiseVolume two, one;
    fillWaveVolume(turbulence, paper, half, two, 2);
    fillWaveVolume(turbulence, paper, half, one, 1);
    CHECK(one.values == two.values);
    NoiseVolume inPlace = turbulence;
    fillWaveVolume(inPlace, paper, half, inPlace);
    CHECK(inPlace.values == two.values);
    // The right size already: the same storage is refilled.
    const float* storage = two.values.data();
    fillWaveVolume(turbulence, calmWaves(), half, two);
    CHECK(two.values.data() == storage);
    NoiseVolume calm;
    fillWaveVolume(turbulence, calmWaves(), half, calm);
    CHECK(two.values == calm.values);

    // No waves: the wave term is the flat 0.5.
    fillWaveVolume(turbulence, {}, half, out);
    CHECK(out.at(3, 4, 5) == Approx(0.5f * turbulence.at(3, 4, 5) + 0.25f));
    CHECK_THROWS(fillWaveVolume(turbulence, paper, WaveVolumeParams{8.0f, 1.0f, 1.5f}, out));
    CHECK_THROWS(fillWaveVolume(turbulence, paper, WaveVolumeParams{0.0f, 1.0f, 0.5f}, out));
    CHECK_THROWS(fillWaveVolume(NoiseVolume{}, paper, half, out));
}

TEST_CASE("the volume loops in time: slices D-1 and 0 are neighbours", "[waves][volume]") {
    const NoiseVolume turbulence = turbulenceVolume(NoiseSize{32, 32, 64}, 11, 8);
    for (const std::string& preset : wavePresetNames()) {
        for (float weight : {0.5f, 1.0f}) {
            NoiseVolume v;
            fillWaveVolume(turbulence, wavePreset(preset), WaveVolumeParams{8.0f, 1.0f, weight}, v);
            const float wrap = sliceDifference(v, v.depth - 1, 0);
            const Steps steps = neighbourSteps(v);
            INFO(preset << " weight " << weight << ": wrap " << wrap << ", steps " << steps.smallest
                        << ".." << steps.largest);
            CHECK(steps.smallest > 0.0f);
            // As large as a step (not a repeated slice), and no larger (no jump).
            CHECK(wrap >= 0.999f * steps.smallest);
            CHECK(wrap <= 1.001f * steps.largest);
        }
    }
    // A fractional phi breaks the loop: the jump at the wrap is many neighbouring steps.
    std::vector<Wave> slow = paperWaves();
    for (Wave& w : slow) {
        w.timeFrequency = 1.5f;
    }
    NoiseVolume v;
    fillWaveVolume(turbulence, slow, WaveVolumeParams{8.0f, 1.0f, 1.0f}, v);
    CHECK(sliceDifference(v, v.depth - 1, 0) > 5.0f * neighbourSteps(v).largest);
}

TEST_CASE("the mixed volume's mean from its parts matches the measured mean", "[waves][volume]") {
    const NoiseVolume turbulence = turbulenceVolume(NoiseSize{32, 32, 32}, 5, 8);
    const float turbulenceMean = volumeMean(turbulence);
    CHECK(turbulenceMean > 0.3f);
    CHECK(turbulenceMean < 0.7f);
    // Snapped to the pool (space) and with integer phi (time), every wave's grid average is its
    // analytic mean, so the volume's measured mean is the mean from the parts.
    const WaveVolumeParams params{8.0f, 1.0f, 0.7f};
    for (const std::string& preset : wavePresetNames()) {
        std::vector<Wave> waves;
        for (const Wave& w : wavePreset(preset)) {
            waves.push_back(snapToTile(w, params.poolWidth, params.scale).wave);
        }
        NoiseVolume v;
        fillWaveVolume(turbulence, waves, params, v);
        INFO(preset);
        CHECK(waveVolumeMean(waves, params, turbulenceMean) == Approx(volumeMean(v)).margin(2e-6));
    }
    // Paper: (1 - 0.7) m + 0.7 * (0.6 - 0) / 1.5.
    CHECK(waveVolumeMean(paperWaves(), params, 0.5f) == Approx(0.3f * 0.5f + 0.7f * 0.4f));
    // Height scale of the wave part: height * weight / (max - min) = 0.05 * 0.7 / 1.5.
    CHECK(waveVolumeHeightScale(paperWaves(), params, 0.05f) == Approx(0.05f * 0.7f / 1.5f));
    CHECK(waveVolumeHeightScale({}, params, 0.05f) == 0.0f);
}

TEST_CASE("WaveSliceMixer: slice by slice, in place, the volume fillWaveVolume makes",
          "[waves][volume]") {
    const NoiseVolume turbulence = turbulenceVolume(NoiseSize{32, 16, 16}, 5, 4);
    const WaveVolumeParams params{8.0f, 1.7f, 0.4f};
    const std::vector<Wave> waves = wavePreset("choppy");
    NoiseVolume whole;
    fillWaveVolume(turbulence, waves, params, whole);
    const NoiseVolume ref = reference::waveVolume(turbulence, waves, params);
    const WaveSliceMixer mixer(turbulence.size(), waves, params);
    const std::size_t sliceSize = 32 * 16;
    // In reverse order, as a streaming generator may hand the slices over in any order.
    for (int z = turbulence.depth - 1; z >= 0; --z) {
        const auto begin = turbulence.values.begin() + static_cast<std::ptrdiff_t>(sliceSize) * z;
        std::vector<float> slice(begin, begin + static_cast<std::ptrdiff_t>(sliceSize));
        mixer.mix(z, slice.data());
        for (std::size_t i = 0; i < sliceSize; ++i) {
            const std::size_t at = sliceSize * static_cast<std::size_t>(z) + i;
            REQUIRE(slice[i] == whole.values[at]);  // the same code: the same bits
            REQUIRE(slice[i] == Approx(ref.values[at]).margin(1e-5));
        }
    }
    std::vector<float> slice(sliceSize);
    CHECK_THROWS_AS(mixer.mix(16, slice.data()), std::invalid_argument);
    CHECK_THROWS_AS(mixer.mix(-1, slice.data()), std::invalid_argument);
}

namespace {

// Each wave's share of the variance of the sum over the pool (8 m at the scale of 2) and the
// loop, sampled on a grid.
std::vector<double> varianceShares(const std::vector<Wave>& waves) {
    std::vector<double> variance;
    double total = 0.0;
    for (const Wave& w : waves) {
        double sum = 0.0;
        double squares = 0.0;
        int n = 0;
        for (int i = 0; i < 64; ++i) {
            for (int j = 0; j < 64; ++j) {
                for (int k = 0; k < 16; ++k) {
                    const float x = 2.0f * (-4.0f + 8.0f * (static_cast<float>(i) + 0.5f) / 64.0f);
                    const float z = 2.0f * (-4.0f + 8.0f * (static_cast<float>(j) + 0.5f) / 64.0f);
                    const float t = 6.2831853f * static_cast<float>(k) / 16.0f;
                    const double h = waveHeight(w, x, z, t);
                    sum += h;
                    squares += h * h;
                    ++n;
                }
            }
        }
        const double mean = sum / n;
        variance.push_back(squares / n - mean * mean);
        total += variance.back();
    }
    for (double& v : variance) {
        v /= total;
    }
    return variance;
}

}  // namespace

TEST_CASE(
    "the course paper's third wave carries the course paper's height; no pool wave carries more "
    "than a "
    "quarter",
    "[waves]") {
    // W3 = 0.05 (sin + 2)^3 has 97% of the course paper preset's variance: the sum looks like one
    // wave.
    const std::vector<double> paper = varianceShares(paperWaves());
    CHECK(paper[2] > 0.95);
    const std::vector<double> pool = varianceShares(poolWaves());
    REQUIRE(pool.size() == 8);
    for (double share : pool) {
        CHECK(share < 0.25);
    }
}

TEST_CASE("the pool's waves tile across the pool and loop in time", "[waves]") {
    for (const Wave& w : poolWaves()) {
        const TiledWave snapped = snapToTile(w, 8.0f, 2.0f);
        CHECK(snapped.wave.directionDegrees == Approx(w.directionDegrees).margin(0.01));
        CHECK(snapped.wave.spatialFrequency == Approx(w.spatialFrequency).margin(1e-4));
        CHECK(w.timeFrequency == snapTimeFrequency(w.timeFrequency));
    }
}
