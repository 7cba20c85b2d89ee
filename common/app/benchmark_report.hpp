// The --benchmark table: the frame time and what each pass costs, in ms and in the calibration
// unit U measured in the same run (common/app/calibration.hpp).
#pragma once

#include "common/gl/gpu_timer.hpp"

#include <string>
#include <vector>

namespace water {

// What a benchmark run measured, besides the timer's passes.
struct BenchmarkSamples {
    std::string chapterId;
    int frames = 0;  // as asked for with --benchmark N, after the warm-up frame
    int width = 0;   // the headless target's size (0x0 in a window)
    int height = 0;
    std::vector<double> frameMs;        // the clock around whole frames (the even ones)
    std::vector<double> calibrationMs;  // the unit, once a frame
};

// Prints the table to stdout.
void printBenchmark(const BenchmarkSamples& samples, const GpuTimer& timer);

}  // namespace water
