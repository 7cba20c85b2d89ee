#include "chapters/04_sine_waves/waves.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <stdexcept>
#include <system_error>
#include <thread>

namespace water {

bool operator==(const Wave& a, const Wave& b) {
    return a.amplitude == b.amplitude && a.directionDegrees == b.directionDegrees &&
           a.spatialFrequency == b.spatialFrequency && a.timeFrequency == b.timeFrequency &&
           a.phase == b.phase && a.bias == b.bias && a.exponent == b.exponent;
}

bool operator!=(const Wave& a, const Wave& b) {
    return !(a == b);
}

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kTwoPi = 2.0 * kPi;

double radians(float degrees) {
    return static_cast<double>(degrees) * (kPi / 180.0);
}

// y^p for an integer p >= 0 by repeated multiplication: defined for a negative y too.
double integerPower(double y, int p) {
    double r = 1.0;
    for (int e = 0; e < p; ++e) {
        r *= y;
    }
    return r;
}

void checkFinite(const char* field, float value) {
    if (!std::isfinite(value)) {
        throw std::invalid_argument(std::string("waves: ") + field + " is not a finite number");
    }
}

// (sum - min) / (max - min) as scale * sum + offset, with the flat case mapped to 0.5.
struct Normalisation {
    double scale = 0.0, offset = 0.5;
};

Normalisation normalisationOf(const std::vector<Wave>& waves) {
    const WaveRange range = waveSumRange(waves);
    const double width = static_cast<double>(range.max) - static_cast<double>(range.min);
    if (!(width > 0.0)) {
        return Normalisation{};
    }
    return Normalisation{1.0 / width, -static_cast<double>(range.min) / width};
}

}  // namespace

void checkWave(const Wave& wave) {
    checkFinite("amplitude", wave.amplitude);
    checkFinite("direction", wave.directionDegrees);
    checkFinite("spatial frequency", wave.spatialFrequency);
    checkFinite("time frequency", wave.timeFrequency);
    checkFinite("phase", wave.phase);
    checkFinite("bias", wave.bias);
    if (wave.exponent < 1) {
        throw std::invalid_argument("waves: exponent " + std::to_string(wave.exponent) +
                                    " is not an integer >= 1");
    }
}

void checkWaves(const std::vector<Wave>& waves) {
    if (waves.size() > static_cast<std::size_t>(kMaxWaves)) {
        throw std::invalid_argument("waves: " + std::to_string(waves.size()) + " waves, at most " +
                                    std::to_string(kMaxWaves));
    }
    for (const Wave& w : waves) {
        checkWave(w);
    }
}

float wavePhase(const Wave& wave, float x, float z, float t) {
    const double theta = radians(wave.directionDegrees);
    const double along = std::cos(theta) * x + std::sin(theta) * z;
    return static_cast<float>(static_cast<double>(wave.timeFrequency) * t -
                              static_cast<double>(wave.spatialFrequency) * along + wave.phase);
}

float waveHeight(const Wave& wave, float x, float z, float t) {
    const double theta = radians(wave.directionDegrees);
    const double u =
        static_cast<double>(wave.timeFrequency) * t -
        static_cast<double>(wave.spatialFrequency) * (std::cos(theta) * x + std::sin(theta) * z) +
        wave.phase;
    return static_cast<float>(wave.amplitude *
                              integerPower(std::sin(u) + wave.bias, wave.exponent));
}

float waveSum(const std::vector<Wave>& waves, float x, float z, float t) {
    double sum = 0.0;
    for (const Wave& w : waves) {
        sum += static_cast<double>(waveHeight(w, x, z, t));
    }
    return static_cast<float>(sum);
}

float wavePhasePeriod(const Wave& wave) {
    const bool halfPeriod = wave.bias == 0.0f && wave.exponent % 2 == 0;
    return static_cast<float>(halfPeriod ? kPi : kTwoPi);
}

float waveWavelength(const Wave& wave) {
    return wavePhasePeriod(wave) / std::abs(wave.spatialFrequency);
}

float waveTimePeriod(const Wave& wave) {
    return wavePhasePeriod(wave) / std::abs(wave.timeFrequency);
}

std::vector<Wave> paperWaves() {
    //     A      theta  omega phi  c     b     p
    return {Wave{0.10f, 45.0f, 1.0f, 1.0f, 0.0f, 0.0f, 2},
            Wave{0.05f, 30.0f, 1.0f, 1.0f, 1.0f, 0.0f, 1},
            Wave{0.05f, 0.0f, 1.0f, 1.0f, 0.0f, 2.0f, 3}};
}

std::vector<Wave> calmWaves() {
    return {Wave{0.06f, 20.0f, 0.5f, 1.0f, 0.0f, 0.0f, 1},
            Wave{0.03f, 325.0f, 0.8f, 1.0f, 2.0f, 0.0f, 1}};
}

std::vector<Wave> choppyWaves() {
    // (sin + 1)^2 lies in [0, 4] and is peaked at its crest, flat in its trough.
    return {Wave{0.020f, 0.0f, 1.5f, 1.0f, 0.0f, 1.0f, 2},
            Wave{0.015f, 60.0f, 2.1f, 2.0f, 1.3f, 1.0f, 2},
            Wave{0.012f, 120.0f, 2.7f, 2.0f, 4.1f, 1.0f, 2},
            Wave{0.018f, 200.0f, 1.8f, 1.0f, 2.2f, 1.0f, 2},
            Wave{0.008f, 260.0f, 3.1f, 3.0f, 0.7f, 1.0f, 3},
            Wave{0.010f, 330.0f, 2.4f, 2.0f, 5.5f, 1.0f, 2}};
}

std::vector<Wave> poolWaves() {
    // The course paper's swell - its first two waves, snapped to the pool as waves.tileable would;
    // its third, which carries almost all of the course paper's height, is left out - and six
    // ripples 0.57-0.65 m long from six directions about 60 degrees apart, so that their crests
    // cross in cells rather than squares. Every wave vector is a whole number of periods across the
    // 8 m pool at the scale of 2 (the pairs below), so the water tiles whatever waves.tileable
    // says.
    //     A      theta     omega    phi   c     b     p
    return {Wave{0.100f, 45.0f, 1.1107f, 1.0f, 0.0f, 0.0f, 2},      // (2, 2)
            Wave{0.050f, 26.565f, 0.8781f, 1.0f, 1.0f, 0.0f, 1},    // (2, 1)
            Wave{0.035f, 8.746f, 5.1651f, 4.0f, 0.0f, 0.0f, 1},     // (13, 2), 0.61 m
            Wave{0.030f, 71.565f, 4.9673f, 4.0f, 1.7f, 0.0f, 1},    // (4, 12), 0.63 m
            Wave{0.035f, 135.000f, 4.9982f, 5.0f, 4.1f, 0.0f, 1},   // (-9, 9), 0.63 m
            Wave{0.030f, 201.038f, 5.4697f, 4.0f, 2.9f, 0.0f, 1},   // (-13, -5), 0.57 m
            Wave{0.030f, 255.964f, 4.8574f, 3.0f, 5.3f, 0.0f, 1},   // (-3, -12), 0.65 m
            Wave{0.035f, 321.340f, 5.0290f, 5.0f, 0.9f, 0.0f, 1}};  // (10, -8), 0.62 m
}

const std::vector<std::string>& wavePresetNames() {
    static const std::vector<std::string> names{"paper", "calm", "choppy", "pool"};
    return names;
}

std::vector<Wave> wavePreset(const std::string& name) {
    if (name == "paper") {
        return paperWaves();
    }
    if (name == "calm") {
        return calmWaves();
    }
    if (name == "choppy") {
        return choppyWaves();
    }
    if (name == "pool") {
        return poolWaves();
    }
    std::string choices;
    for (const std::string& n : wavePresetNames()) {
        choices += (choices.empty() ? "" : "|") + n;
    }
    throw std::invalid_argument("waves: unknown preset '" + name + "' (" + choices + ")");
}

WaveRange waveRange(const Wave& wave) {
    // y = s + b runs over [b - 1, b + 1]; y^p is increasing for odd p, and for even p
    // decreasing then increasing with its minimum 0 at y = 0.
    const double lo = static_cast<double>(wave.bias) - 1.0;
    const double hi = static_cast<double>(wave.bias) + 1.0;
    const double atLo = integerPower(lo, wave.exponent);
    const double atHi = integerPower(hi, wave.exponent);
    double least = std::min(atLo, atHi);
    const double most = std::max(atLo, atHi);
    if (wave.exponent % 2 == 0 && lo <= 0.0 && hi >= 0.0) {
        least = 0.0;
    }
    const double a = wave.amplitude;
    if (a >= 0.0) {
        return WaveRange{static_cast<float>(a * least), static_cast<float>(a * most)};
    }
    return WaveRange{static_cast<float>(a * most), static_cast<float>(a * least)};
}

WaveRange waveSumRange(const std::vector<Wave>& waves) {
    double least = 0.0, most = 0.0;
    for (const Wave& w : waves) {
        const WaveRange r = waveRange(w);
        least += static_cast<double>(r.min);
        most += static_cast<double>(r.max);
    }
    return WaveRange{static_cast<float>(least), static_cast<float>(most)};
}

float waveMean(const Wave& wave) {
    // E[(s + b)^p] = sum over k of C(p, k) * b^(p-k) * E[s^k]; E[s^k] = 0 for odd k and
    // (k-1)!!/k!! for even k, built up as E[s^k] = E[s^(k-2)] * (k-1)/k.
    const int p = wave.exponent;
    const double b = wave.bias;
    double mean = 0.0;
    double binomial = 1.0;    // C(p, k)
    double sineMoment = 1.0;  // E[s^k] for even k
    for (int k = 0; k <= p; ++k) {
        if (k > 0) {
            binomial = binomial * static_cast<double>(p - k + 1) / static_cast<double>(k);
        }
        if (k % 2 == 0) {
            if (k > 0) {
                sineMoment *= static_cast<double>(k - 1) / static_cast<double>(k);
            }
            mean += binomial * integerPower(b, p - k) * sineMoment;
        }
    }
    return static_cast<float>(static_cast<double>(wave.amplitude) * mean);
}

float waveSumMean(const std::vector<Wave>& waves) {
    double sum = 0.0;
    for (const Wave& w : waves) {
        sum += static_cast<double>(waveMean(w));
    }
    return static_cast<float>(sum);
}

TiledWave snapToTile(const Wave& wave, float poolWidth, float scale) {
    if (!(poolWidth > 0.0f) || !std::isfinite(poolWidth) || !(scale > 0.0f) ||
        !std::isfinite(scale)) {
        throw std::invalid_argument("waves: snapToTile needs a pool width and a scale > 0");
    }
    const double theta = radians(wave.directionDegrees);
    const double omega = wave.spatialFrequency;
    // Cycles of u across the pool: k * L / (2 pi), k in radians per metre.
    const double perCycle = static_cast<double>(scale) * poolWidth / kTwoPi;
    const double cx = omega * std::cos(theta) * perCycle;
    const double cz = omega * std::sin(theta) * perCycle;
    long nx = std::lround(cx);
    long nz = std::lround(cz);
    if (nx == 0 && nz == 0 && omega != 0.0) {
        // Too long to fit once: one cycle along the larger component, keeping its sign.
        if (std::abs(cx) >= std::abs(cz)) {
            nx = cx < 0.0 ? -1 : 1;
        } else {
            nz = cz < 0.0 ? -1 : 1;
        }
    }
    TiledWave tiled;
    tiled.wave = wave;
    tiled.cyclesX = static_cast<int>(nx);
    tiled.cyclesZ = static_cast<int>(nz);
    if (nx == 0 && nz == 0) {
        tiled.wave.spatialFrequency = 0.0f;
        return tiled;
    }
    const double fx = static_cast<double>(nx), fz = static_cast<double>(nz);
    double degrees = std::atan2(fz, fx) * (180.0 / kPi);
    if (degrees < 0.0) {
        degrees += 360.0;
    }
    tiled.wave.directionDegrees = static_cast<float>(degrees);
    tiled.wave.spatialFrequency = static_cast<float>(std::sqrt(fx * fx + fz * fz) / perCycle);
    return tiled;
}

float snapTimeFrequency(float timeFrequency) {
    if (timeFrequency == 0.0f) {
        return 0.0f;
    }
    const float whole = std::max(1.0f, std::round(std::abs(timeFrequency)));
    return timeFrequency < 0.0f ? -whole : whole;
}

void checkWaveVolumeParams(const WaveVolumeParams& params) {
    if (!(params.poolWidth > 0.0f) || !std::isfinite(params.poolWidth)) {
        throw std::invalid_argument("waves: pool width must be > 0");
    }
    if (!(params.scale > 0.0f) || !std::isfinite(params.scale)) {
        throw std::invalid_argument("waves: scale must be > 0");
    }
    if (!(params.weight >= 0.0f && params.weight <= 1.0f)) {
        throw std::invalid_argument("waves: weight must lie in [0, 1]");
    }
}

float texelCentreToPool(int i, int n, float poolWidth) {
    return static_cast<float>(((static_cast<double>(i) + 0.5) / static_cast<double>(n) - 0.5) *
                              poolWidth);
}

float sliceTime(int k, int depth) {
    return static_cast<float>(static_cast<double>(k) / static_cast<double>(depth) * kTwoPi);
}

float waveVolumeSliceCoordinate(float t, int depth) {
    const double r = static_cast<double>(t) / kTwoPi + 0.5 / static_cast<double>(depth);
    return static_cast<float>(r - std::floor(r));
}

float waveVolumeTexel(const NoiseVolume& turbulence, const std::vector<Wave>& waves,
                      const WaveVolumeParams& params, int i, int j, int k) {
    const float x = params.scale * texelCentreToPool(i, turbulence.width, params.poolWidth);
    const float z = params.scale * texelCentreToPool(j, turbulence.height, params.poolWidth);
    const float t = sliceTime(k, turbulence.depth);
    const WaveRange range = waveSumRange(waves);
    const float normalised = range.max > range.min
                                 ? (waveSum(waves, x, z, t) - range.min) / (range.max - range.min)
                                 : 0.5f;
    const float w = params.weight;
    return (1.0f - w) * turbulence.at(i, j, k) + w * normalised;
}

// The fast generator
// ------------------
// Per wave, u = a - bz - bx with a = phi*t + c (per slice), bz = kz*z (per row) and bx = kx*x
// (per column), k = scale*omega*(cos theta, sin theta). With alpha = a - bz, once per row,
//     sin(u) = sin(alpha)*cos(bx) - cos(alpha)*sin(bx),
// so a texel needs two multiplies per wave on column tables of cos(bx), sin(bx): no sine call
// per texel. sin(alpha) and cos(alpha) come from per-slice and per-row tables by the same
// identity, in double. Each row then runs as short loops over W floats (the base, its integer
// power, the weighted sum, the mix) that the compiler vectorises.

namespace {

struct WaveTables {
    float amplitude, bias;
    int exponent;
    std::vector<float> cosX, sinX;   // per column: cos(kx*x), sin(kx*x)
    std::vector<double> cosZ, sinZ;  // per row: cos(kz*z), sin(kz*z)
    std::vector<double> cosA, sinA;  // per slice: cos(phi*t + c), sin(phi*t + c)
};

}  // namespace

struct WaveVolumeJob {
    NoiseSize size;
    std::vector<WaveTables> waves;
    float keep;        // 1 - weight
    float waveScale;   // weight / (max - min)
    float waveOffset;  // weight * (0.5 if flat, else -min / (max - min))
};

namespace {

constexpr int kBlock = 8;

// Per-thread rows of W floats, allocated before the threads start.
struct RowScratch {
    std::vector<float> base, power, sum;
};

// Row j of slice k: `in` the turbulence's row, `out` the mixed row (may be `in` itself).
void fillRow(const WaveVolumeJob& job, RowScratch& scratch, int j, int k, const float* in,
             float* out) {
    const int n = job.size.width;
    float* __restrict base = scratch.base.data();
    float* __restrict power = scratch.power.data();
    float* __restrict sum = scratch.sum.data();
    std::fill(sum, sum + n, 0.0f);

    for (const WaveTables& w : job.waves) {
        const std::size_t jj = static_cast<std::size_t>(j), kk = static_cast<std::size_t>(k);
        // alpha = a - bz: sin and cos by the difference formulas.
        const float sinAlpha =
            static_cast<float>(w.sinA[kk] * w.cosZ[jj] - w.cosA[kk] * w.sinZ[jj]);
        const float cosAlpha =
            static_cast<float>(w.cosA[kk] * w.cosZ[jj] + w.sinA[kk] * w.sinZ[jj]);
        const float* __restrict cx = w.cosX.data();
        const float* __restrict sx = w.sinX.data();
        const float bias = w.bias;
        for (int i = 0; i < n; ++i) {
            base[i] = sinAlpha * cx[i] - cosAlpha * sx[i] + bias;
        }
        std::copy(base, base + n, power);
        for (int e = 1; e < w.exponent; ++e) {
            for (int i = 0; i < n; ++i) {
                power[i] *= base[i];
            }
        }
        const float a = w.amplitude;
        for (int i = 0; i < n; ++i) {
            sum[i] += a * power[i];
        }
    }

    // The mix. `out` may be the turbulence itself, so each block is read whole before it is
    // written: correct in place, and still vectorised.
    const float keep = job.keep, waveScale = job.waveScale, waveOffset = job.waveOffset;
    int i = 0;
    for (; i + kBlock <= n; i += kBlock) {
        float row[kBlock];
        for (int q = 0; q < kBlock; ++q) {
            row[q] = keep * in[i + q] + (waveScale * sum[i + q] + waveOffset);
        }
        for (int q = 0; q < kBlock; ++q) {
            out[i + q] = row[q];
        }
    }
    for (; i < n; ++i) {
        out[i] = keep * in[i] + (waveScale * sum[i] + waveOffset);
    }
}

// One whole slice k: `in` and `out` hold W x H values, x fastest (`out` may be `in`).
void fillSlice(const WaveVolumeJob& job, RowScratch& scratch, int k, const float* in, float* out) {
    const auto row = static_cast<std::size_t>(job.size.width);
    for (int j = 0; j < job.size.height; ++j) {
        const std::size_t offset = row * static_cast<std::size_t>(j);
        fillRow(job, scratch, j, k, in + offset, out + offset);
    }
}

RowScratch makeScratch(int width) {
    RowScratch s;
    const auto n = static_cast<std::size_t>(width);
    s.base.resize(n);
    s.power.resize(n);
    s.sum.resize(n);
    return s;
}

void fillSlices(const WaveVolumeJob& job, const NoiseVolume& turbulence, float* out,
                RowScratch& scratch, std::atomic<int>& nextSlice) {
    const std::size_t sliceSize =
        static_cast<std::size_t>(job.size.width) * static_cast<std::size_t>(job.size.height);
    for (;;) {
        const int k = nextSlice.fetch_add(1, std::memory_order_relaxed);
        if (k >= job.size.depth) {
            return;
        }
        const std::size_t offset = sliceSize * static_cast<std::size_t>(k);
        fillSlice(job, scratch, k, turbulence.values.data() + offset, out + offset);
    }
}

WaveTables tablesOf(const Wave& wave, NoiseSize volume, const WaveVolumeParams& params) {
    WaveTables t;
    t.amplitude = wave.amplitude;
    t.bias = wave.bias;
    t.exponent = wave.exponent;
    const double theta = radians(wave.directionDegrees);
    const double k = static_cast<double>(params.scale) * wave.spatialFrequency;
    const double kx = k * std::cos(theta), kz = k * std::sin(theta);
    const double width = params.poolWidth;
    for (int i = 0; i < volume.width; ++i) {
        const double x = ((i + 0.5) / volume.width - 0.5) * width;
        t.cosX.push_back(static_cast<float>(std::cos(kx * x)));
        t.sinX.push_back(static_cast<float>(std::sin(kx * x)));
    }
    for (int j = 0; j < volume.height; ++j) {
        const double z = ((j + 0.5) / volume.height - 0.5) * width;
        t.cosZ.push_back(std::cos(kz * z));
        t.sinZ.push_back(std::sin(kz * z));
    }
    for (int s = 0; s < volume.depth; ++s) {
        const double a =
            static_cast<double>(wave.timeFrequency) * (s * kTwoPi / volume.depth) + wave.phase;
        t.cosA.push_back(std::cos(a));
        t.sinA.push_back(std::sin(a));
    }
    return t;
}

}  // namespace

WaveSliceMixer::WaveSliceMixer(NoiseSize size, const std::vector<Wave>& waves,
                               const WaveVolumeParams& params) {
    checkNoiseSize(size);
    checkWaves(waves);
    checkWaveVolumeParams(params);
    auto job = std::make_shared<WaveVolumeJob>();
    job->size = size;
    for (const Wave& w : waves) {
        job->waves.push_back(tablesOf(w, size, params));
    }
    const Normalisation norm = normalisationOf(waves);
    const double weight = params.weight;
    job->keep = static_cast<float>(1.0 - weight);
    job->waveScale = static_cast<float>(weight * norm.scale);
    job->waveOffset = static_cast<float>(weight * norm.offset);
    job_ = std::move(job);
}

void WaveSliceMixer::mix(int z, float* slice) const {
    if (z < 0 || z >= job_->size.depth) {
        throw std::invalid_argument("wave slice " + std::to_string(z) + " is outside 0.." +
                                    std::to_string(job_->size.depth - 1));
    }
    RowScratch scratch = makeScratch(job_->size.width);
    fillSlice(*job_, scratch, z, slice, slice);
}

void fillWaveVolume(const NoiseVolume& turbulence, const std::vector<Wave>& waves,
                    const WaveVolumeParams& params, NoiseVolume& out, int threads) {
    checkNoiseVolume(turbulence);
    const WaveSliceMixer mixer(turbulence.size(), waves, params);
    if (&out != &turbulence) {
        if (out.values.size() != turbulence.values.size()) {
            out.values.clear();  // no copy of the old values when the storage grows
            out.values.resize(turbulence.values.size());
        }
        out.width = turbulence.width;
        out.height = turbulence.height;
        out.depth = turbulence.depth;
    }
    float* outValues = out.values.data();

    int workers = threads > 0 ? threads : static_cast<int>(std::thread::hardware_concurrency());
    workers = std::clamp(workers, 1, turbulence.depth);
    std::vector<RowScratch> scratch;
    for (int w = 0; w < workers; ++w) {
        scratch.push_back(makeScratch(turbulence.width));
    }
    std::atomic<int> nextSlice{0};
    std::vector<std::thread> pool;
    pool.reserve(static_cast<std::size_t>(workers));
    const WaveVolumeJob& job = *mixer.job_;
    for (int w = 1; w < workers; ++w) {
        try {
            pool.emplace_back(fillSlices, std::cref(job), std::cref(turbulence), outValues,
                              std::ref(scratch[static_cast<std::size_t>(w)]), std::ref(nextSlice));
        } catch (const std::system_error&) {
            break;  // fewer threads: the calling thread does the rest
        }
    }
    fillSlices(job, turbulence, outValues, scratch[0], nextSlice);
    for (std::thread& t : pool) {
        t.join();
    }
}

float waveVolumeMean(const std::vector<Wave>& waves, const WaveVolumeParams& params,
                     float turbulenceMean) {
    const Normalisation norm = normalisationOf(waves);
    const double waveTerm = norm.scale * waveSumMean(waves) + norm.offset;
    const double w = params.weight;
    return static_cast<float>((1.0 - w) * turbulenceMean + w * waveTerm);
}

float volumeMean(const NoiseVolume& volume) {
    double sum = 0.0;
    for (const float v : volume.values) {
        sum += static_cast<double>(v);
    }
    return volume.values.empty()
               ? 0.0f
               : static_cast<float>(sum / static_cast<double>(volume.values.size()));
}

float waveVolumeHeightScale(const std::vector<Wave>& waves, const WaveVolumeParams& params,
                            float height) {
    const Normalisation norm = normalisationOf(waves);
    return static_cast<float>(static_cast<double>(height) * params.weight * norm.scale);
}

}  // namespace water
