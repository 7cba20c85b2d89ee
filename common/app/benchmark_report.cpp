#include "common/app/benchmark_report.hpp"

#include "common/app/window.hpp"

#include <algorithm>
#include <cstdio>
#include <utility>

namespace water {
namespace {

struct Stats {
    double min = 0.0;
    double median = 0.0;
    double max = 0.0;
};

Stats stats(std::vector<double> samples) {
    if (samples.empty()) {
        return {};
    }
    std::sort(samples.begin(), samples.end());
    const std::size_t n = samples.size();
    const double median = n % 2 == 1 ? samples[n / 2] : 0.5 * (samples[n / 2 - 1] + samples[n / 2]);
    return {samples.front(), median, samples.back()};
}

}  // namespace

void printBenchmark(const BenchmarkSamples& samples, const GpuTimer& timer) {
    std::printf("benchmark: %s, %d frames at %dx%d, %s\n", samples.chapterId.c_str(),
                samples.frames, samples.width, samples.height, glVersionLine().c_str());
    std::printf(
        "warm-up: one frame before these, not counted (it compiles the shaders and "
        "uploads the textures); of the %d, %d time each pass finished, %d the whole frame\n",
        samples.frames, samples.frames / 2, samples.frames - samples.frames / 2);
    const Stats unit = stats(samples.calibrationMs);
    const double u = unit.median > 0.0 ? unit.median : 1.0;
    std::printf(
        "calibration: 1.00 U = %.3f ms (min %.3f, max %.3f): one full-screen pass, a "
        "bilinear RGBA8 fetch lit with diffuse + Blinn-Phong\n",
        unit.median, unit.min, unit.max);
    // Per pass: the timer query (GPU), and the clock around the finished pass, which is the
    // honest figure on a software renderer (see common/gl/gpu_timer.hpp).
    // The name column fits the longest pass (compare mode's are "off:reflection", ...).
    int nameWidth = 12;
    for (const GpuTimer::PassTimes& pass : timer.passes()) {
        nameWidth = std::max(nameWidth, static_cast<int>(pass.name.size()));
    }
    std::printf("%-*s %28s  %28s  %7s\n", nameWidth, "", "GPU timer query, ms",
                "pass finished, clock, ms", "units");
    std::printf("%-*s %9s %9s %9s  %9s %9s %9s  %7s\n", nameWidth, "pass", "min", "median", "max",
                "min", "median", "max", "U");
    for (const GpuTimer::PassTimes& pass : timer.passes()) {
        const Stats gpu = stats(pass.milliseconds);
        const Stats clock = stats(pass.finishedMilliseconds);
        std::printf("%-*s %9.3f %9.3f %9.3f  %9.3f %9.3f %9.3f  %7.2f\n", nameWidth,
                    pass.name.c_str(), gpu.min, gpu.median, gpu.max, clock.min, clock.median,
                    clock.max, clock.median / u);
    }
    const Stats cpu = stats(samples.frameMs);
    std::printf("%-*s %9s %9s %9s  %9.3f %9.3f %9.3f  %7.2f\n", nameWidth, "whole frame", "", "",
                "", cpu.min, cpu.median, cpu.max, cpu.median / u);
    std::printf("frame time: median %.2f ms = %.2f U, %.1f frames per second\n", cpu.median,
                cpu.median / u, cpu.median > 0.0 ? 1000.0 / cpu.median : 0.0);
}

}  // namespace water
