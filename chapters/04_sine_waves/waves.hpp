// Sine-wave superposition (chapter 04): one form that holds the course paper's three waves exactly,
// their ranges and means computed from the parameters, snapping to a tileable volume, and the
// height volume that builds the waves into the turbulence (texel = mix(turbulence, waves)).
//
// One wave, in the course paper's units (x, z in "paper units", t in seconds):
//
//   W(x, z, t) = A * (sin(u) + b)^p,   u = phi*t - omega*(cos(theta)*x + sin(theta)*z) + c
//
// A amplitude, theta direction (degrees), omega spatial frequency, phi time frequency, c phase,
// b bias, p exponent. u is constant where phi*t = omega*(distance along theta), so crests travel
// along theta at speed phi/omega. p is an integer >= 1, so (sin(u) + b)^p is defined for a
// negative base too (no real pow of a negative number). The course paper's waves are paperWaves().
//
// The world and the course paper's units: pool metres x_m map to paper units by `scale` (x =
// scale*x_m). The GLSL twin is shaders/04_sine_waves/waves.glsl.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "chapters/03_noise/noise.hpp"

namespace water {

struct Wave {
    float amplitude = 0.0f;         // A
    float directionDegrees = 0.0f;  // theta: crests travel along (cos theta, sin theta) in (x, z)
    float spatialFrequency = 1.0f;  // omega, radians per paper unit
    float timeFrequency = 1.0f;     // phi, radians per second
    float phase = 0.0f;             // c, radians
    float bias = 0.0f;              // b, added to sin before the power
    int exponent = 1;               // p, an integer >= 1
};

// Every field equal (a chapter rebuilds its volume when its waves change).
bool operator==(const Wave& a, const Wave& b);
bool operator!=(const Wave& a, const Wave& b);

// The GLSL twin holds at most this many waves (a fixed-size uniform array).
constexpr int kMaxWaves = 8;

// Throws std::invalid_argument naming the bad field: exponent < 1 or a non-finite parameter.
void checkWave(const Wave& wave);
// checkWave on each, and at most kMaxWaves of them.
void checkWaves(const std::vector<Wave>& waves);

// u of the formula above (radians).
float wavePhase(const Wave& wave, float x, float z, float t);
// W(x, z, t), x and z in paper units.
float waveHeight(const Wave& wave, float x, float z, float t);
// Sum of waveHeight over the waves (0 for none).
float waveSum(const std::vector<Wave>& waves, float x, float z, float t);

// (sin(u) + b)^p repeats every pi in u when b = 0 and p is even (sin^2 = (1 - cos 2u) / 2),
// else every 2 pi. The wavelength (paper units) and the period (seconds) follow from it;
// they are infinite for omega = 0 or phi = 0.
float wavePhasePeriod(const Wave& wave);
float waveWavelength(const Wave& wave);
float waveTimePeriod(const Wave& wave);

// The course paper's preset: W1 = 0.1*sin(t - 0.707x - 0.707z)^2, W2 = 0.05*sin(t - 0.866x - 0.5z +
// 1), W3 = 0.05*(sin(t - x) + 2)^3.
std::vector<Wave> paperWaves();
// Two long, low swells: a gentle surface.
std::vector<Wave> calmWaves();
// Six shorter waves from spread directions with sharpened crests ((sin + 1)^p): a rough sea.
std::vector<Wave> choppyWaves();
// A swimming pool's water: the course paper's swell, lower, and short ripples from several
// directions, tileable across the pool. No one wave carries more than a quarter of the height's
// variance.
std::vector<Wave> poolWaves();
// "paper", "calm", "choppy", "pool" (the choices of waves.preset; the first is the default).
const std::vector<std::string>& wavePresetNames();
// The preset of that name; throws std::invalid_argument listing the names for any other.
std::vector<Wave> wavePreset(const std::string& name);

struct WaveRange {
    float min = 0.0f, max = 0.0f;
};

// The exact range of A*(s + b)^p over s in [-1, 1]: every value of one wave lies in it and its
// ends are reached (at sin(u) = +-1, or where s + b = 0 for even p with |b| <= 1).
WaveRange waveRange(const Wave& wave);
// The sum of the ranges: a bound on the wave sum (reached only if the waves line up).
WaveRange waveSumRange(const std::vector<Wave>& waves);
// The mean of one wave over a period of u, analytic: (s + b)^p expanded binomially with
// E[sin^k] = (k-1)!!/k!! for even k and 0 for odd k. The mean over t at any fixed point
// (phi != 0), or over space along theta (omega != 0).
float waveMean(const Wave& wave);
float waveSumMean(const std::vector<Wave>& waves);

// Tiling. A volume that spans the pool (a square of side L metres) and repeats across it only
// matches at its edges if every wave repeats over L: its wave vector in metres,
// k = scale*omega*(cos theta, sin theta), must have k*L a multiple of 2 pi on both axes.
struct TiledWave {
    Wave wave;                     // the input with theta and omega replaced (for the panel)
    int cyclesX = 0, cyclesZ = 0;  // whole periods of u across the pool along x and along z
};
// The nearest such wave vector: each component of k*L/(2 pi) rounded to an integer. Never the
// zero vector unless omega is 0 (a wave too long to fit once gets one cycle along its larger
// component). Throws std::invalid_argument unless poolWidth > 0 and scale > 0.
TiledWave snapToTile(const Wave& wave, float poolWidth, float scale);

// The volume's third axis is time t in [0, 2 pi): it loops only if every wave has
// W(t + 2 pi) = W(t), i.e. an integer phi. This is the nearest integer, never 0 unless phi is
// 0 (so a slow wave keeps moving). The chapter builds its volume from waves with phi snapped
// (always, not only with waves.tileable: a fractional phi would jump once per loop) and shows
// the snapped phi in the panel; the animation then runs the slice coordinate as t / (2 pi).
float snapTimeFrequency(float timeFrequency);

// The height volume: texel (i, j, k) of a W x H x D volume holds
//   mix(turbulence[i, j, k], (waveSum(scale*x, scale*z, t) - min) / (max - min), weight)
// with pool x = ((i + 0.5)/W - 0.5)*L, pool z = ((j + 0.5)/H - 0.5)*L metres (volume y is
// pool z), t = k/D * 2 pi, and [min, max] = waveSumRange(waves). With max == min (no waves, or
// all flat) the normalised wave term is 0.5.
struct WaveVolumeParams {
    float poolWidth = 8.0f;  // L, metres: the volume spans the pool once
    float scale = 1.0f;      // paper units per metre
    float weight = 0.5f;     // 0 = turbulence only, 1 = waves only
};

// Throws std::invalid_argument: poolWidth and scale > 0, weight in [0, 1], all finite.
void checkWaveVolumeParams(const WaveVolumeParams& params);

// The centre of texel i of n across the pool, metres: ((i + 0.5)/n - 0.5)*L.
float texelCentreToPool(int i, int n, float poolWidth);
// The waves' loop: every phi a whole number (snapTimeFrequency), so the water at time t is the
// water at t + 2 pi.
inline constexpr double kWavePeriodSeconds = 6.283185307179586;

// Time of slice k of D: k/D * 2 pi. Its texture coordinate is (k + 0.5)/D: the inverse is
// waveVolumeSliceCoordinate(t, D) = t/(2 pi) + 0.5/D, wrapped into [0, 1).
float sliceTime(int k, int depth);
float waveVolumeSliceCoordinate(float t, int depth);

// One texel by the definition above, straightforwardly (one waveSum call): the version to read
// first. fillWaveVolume computes the same, fast.
float waveVolumeTexel(const NoiseVolume& turbulence, const std::vector<Wave>& waves,
                      const WaveVolumeParams& params, int i, int j, int k);

// The whole volume, fast: per wave, sin(u) = sin(a - bx) with a = phi*t + c - bz per row and
// bx per column, so one row costs two multiplies per wave and texel (see waves.cpp). The slices
// are shared out over `threads` threads (0 = hardware_concurrency()). Agrees with the per-texel
// definition to about 2e-7. Throws std::invalid_argument on a bad volume, wave or parameter.
// Reuses out.values' storage when it already has the right size; `out` may be `turbulence`
// itself (in place). Reuse it: at 256^3 the computation takes about 15 ms on 2 cores, but a
// fresh 64 MB output (zero-fill and page faults) took about 200 ms more on the test machine. At
// start-up, the random lattice, done with once the turbulence exists, has the right size.
void fillWaveVolume(const NoiseVolume& turbulence, const std::vector<Wave>& waves,
                    const WaveVolumeParams& params, NoiseVolume& out, int threads = 0);

// The same, one z slice at a time, in place: for a chapter that streams its volume slice by
// slice into a texture and keeps no volume of floats (NoiseTexture::build's `finish`). The
// tables are made once; mix() may run on several threads at once.
struct WaveVolumeJob;
class WaveSliceMixer {
  public:
    // Throws std::invalid_argument on a bad size, wave or parameter.
    WaveSliceMixer(NoiseSize size, const std::vector<Wave>& waves, const WaveVolumeParams& params);
    // `slice`: the W x H turbulence values of slice z (x fastest), replaced by the mix.
    void mix(int z, float* slice) const;

  private:
    friend void fillWaveVolume(const NoiseVolume&, const std::vector<Wave>&,
                               const WaveVolumeParams&, NoiseVolume&, int);
    std::shared_ptr<const WaveVolumeJob> job_;
};

// The mean of the mixed volume from its parts: (1 - weight)*turbulenceMean +
// weight*(waveSumMean - min)/(max - min). Exact when every wave repeats over the pool and in t
// (snapped); otherwise close. Heights centred on the water plane: height*(value - mean).
float waveVolumeMean(const std::vector<Wave>& waves, const WaveVolumeParams& params,
                     float turbulenceMean);
// The measured mean of a volume's values (summed in double), e.g. of the turbulence.
float volumeMean(const NoiseVolume& volume);

// The height scale (world metres per paper-unit of wave sum) that the wave part of the volume
// has once the chapter draws heights as height*(value - mean): height*weight/(max - min) (0 when
// max == min). This is what analyticWaveNormal's heightScale is for the volume's waves.
float waveVolumeHeightScale(const std::vector<Wave>& waves, const WaveVolumeParams& params,
                            float height);

}  // namespace water
