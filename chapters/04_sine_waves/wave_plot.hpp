// Chapter 04's superposition plot: each wave and their sum along the line z = 0 across the
// pool at one time, and where the plot sits (the top right corner, over the sky), for
// drawLinePlot (common/app/ui.hpp). Pure C++, unit-tested (tests/unit/test_wave_plot.cpp).
#pragma once

#include "chapters/04_sine_waves/waves.hpp"
#include "common/core/plot.hpp"

#include <vector>

namespace water {

// W1 ... Wn, then "sum", `samples` values each from x = -poolWidth/2 to +poolWidth/2 (metres;
// the waves see x * scale paper units), at time t.
std::vector<PlotSeries> superpositionSeries(const std::vector<Wave>& waves, float poolWidth,
                                            float scale, float t, int samples = 160);

// The plot's frame in an image of width x height pixels: 1.5 panel places wide in the top
// right corner (slices.hpp's panelRow of 4), x across the pool, y over every wave's and the
// sum's range.
PlotFrame superpositionFrame(int width, int height, const std::vector<Wave>& waves,
                             float poolWidth);

}  // namespace water
