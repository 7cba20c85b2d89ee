// Benchmark: the height volume of chapter 04 (chapters/04_sine_waves/waves.cpp's fillWaveVolume)
// against its literal reference (tests/waves_reference.hpp, one texel at a time, one thread), in
// the same run, on the same turbulence. Exits 1 if they differ by more than 1e-5 anywhere.
//
//   bench_waves [--size N] [--preset NAME]     (N a power of two in 16..256, default 256)
//
// Build with -O2. The last line of output is always
//   speedup: <ratio>x (reference <t> s, fast <t> ms, N^3, preset NAME)
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <stdexcept>
#include <string>
#include <thread>

#include "chapters/03_noise/fast_noise.hpp"
#include "chapters/04_sine_waves/waves.hpp"
#include "tests/waves_reference.hpp"

namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) {
    return std::chrono::duration<double>(Clock::now() - start).count();
}

struct Options {
    int size = 256;
    std::string preset = "paper";
};

Options parse(int argc, char** argv) {
    Options options;
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        if (arg == "--size" && i + 1 < argc) {
            char* end = nullptr;
            const long n = std::strtol(argv[++i], &end, 10);
            if (end == argv[i] || *end != '\0' || n < water::kMinNoiseSize ||
                n > water::kMaxNoiseSize) {
                throw std::invalid_argument(std::string("--size: bad value '") + argv[i] + "'");
            }
            options.size = static_cast<int>(n);
        } else if (arg == "--preset" && i + 1 < argc) {
            options.preset = argv[++i];
        } else {
            throw std::invalid_argument(
                "usage: bench_waves [--size N] [--preset NAME]  (unknown argument '" + arg + "')");
        }
    }
    return options;
}

int run(int argc, char** argv) {
    const Options options = parse(argc, argv);
    const int n = options.size;
    const water::NoiseSize size{n, n, n};
    water::checkNoiseSize(size);
    const std::vector<water::Wave> waves = water::wavePreset(options.preset);
    const water::WaveVolumeParams params{8.0f, 1.0f, 0.5f};

#if (defined(__GNUC__) || defined(__clang__)) && !defined(__OPTIMIZE__)
    std::printf("warning: built without optimisation; build with -O2 for meaningful timings\n");
#endif
    std::printf("wave volume benchmark: %d^3, preset %s (%zu waves), %u hardware threads\n", n,
                options.preset.c_str(), waves.size(), std::thread::hardware_concurrency());

    auto start = Clock::now();
    const water::NoiseVolume turbulence =
        water::turbulenceVolume(size, water::kDefaultNoiseSeed, std::min(32, n));
    std::printf("turbulence:       %.1f ms\n", secondsSince(start) * 1e3);

    const int runs = 7;
    double bestFresh = 1e30;
    water::NoiseVolume fast;
    for (int i = 0; i < runs; ++i) {
        water::NoiseVolume fresh;
        start = Clock::now();
        water::fillWaveVolume(turbulence, waves, params, fresh);
        bestFresh = std::min(bestFresh, secondsSince(start));
        fast = std::move(fresh);
    }
    std::printf("fast, fresh out:  %.2f ms (best of %d, all threads, output allocated)\n",
                bestFresh * 1e3, runs);

    double bestReuse = 1e30;
    for (int i = 0; i < runs; ++i) {
        start = Clock::now();
        water::fillWaveVolume(turbulence, waves, params, fast);
        bestReuse = std::min(bestReuse, secondsSince(start));
    }
    std::printf("fast, reused out: %.2f ms (best of %d, all threads, output storage reused)\n",
                bestReuse * 1e3, runs);

    double bestOne = 1e30;
    for (int i = 0; i < 3; ++i) {
        water::NoiseVolume one = fast;
        start = Clock::now();
        water::fillWaveVolume(turbulence, waves, params, one, 1);
        bestOne = std::min(bestOne, secondsSince(start));
        if (one.values != fast.values) {
            std::printf("FAIL: single-threaded result differs from multi-threaded\n");
            return 1;
        }
    }
    std::printf("fast, 1 thread:   %.2f ms (best of 3, output storage reused)\n", bestOne * 1e3);

    start = Clock::now();
    const water::NoiseVolume ref = water::reference::waveVolume(turbulence, waves, params);
    const double reference = secondsSince(start);
    std::printf("reference:        %.3f s (1 thread, one run)\n", reference);

    double maxDiff = 0.0;
    for (std::size_t i = 0; i < ref.values.size(); ++i) {
        maxDiff = std::max(maxDiff, std::abs(static_cast<double>(ref.values[i]) -
                                             static_cast<double>(fast.values[i])));
    }
    std::printf("max |fast - ref|: %.3g\n", maxDiff);
    if (!(maxDiff <= 1e-5)) {
        std::printf("FAIL: max difference %.3g exceeds 1e-5\n", maxDiff);
        return 1;
    }
    std::printf("speedup: %.1fx (reference %.3f s, fast %.2f ms, %d^3, preset %s)\n",
                reference / bestFresh, reference, bestFresh * 1e3, n, options.preset.c_str());
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    try {
        return run(argc, argv);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "bench_waves: %s\n", e.what());
        return 2;
    }
}
