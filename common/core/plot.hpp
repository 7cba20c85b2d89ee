// A line plot's frame: where on screen it lies and which values it shows, so that drawing a
// curve (common/app/ui.cpp, drawLinePlot) and reading one back from a screenshot (tests) use
// the same mapping. Pure C++, unit-tested (tests/unit/test_plot.cpp).
#pragma once

#include <string>
#include <vector>

namespace water {

struct PlotFrame {
    // The plot area in pixels, from the top-left corner of the image (ImGui's and PNG's
    // convention), and the values at its edges.
    float left = 0.0f, top = 0.0f, width = 1.0f, height = 1.0f;
    float xMin = 0.0f, xMax = 1.0f, yMin = 0.0f, yMax = 1.0f;

    // Pixel column of a value along x, pixel row of a value along y (yMax at the top).
    float column(float x) const;
    float row(float y) const;
    // The value a pixel row stands for: row() undone.
    float valueAtRow(float pixelRow) const;
};

// A plot in the top right corner of an image of width x height pixels, 1.5 panel places wide
// (panelRow(width, height, 4), slices.hpp) and 0.6 of one high, with room for its title above.
// Slot 0 is the first; slot 1 lies under it, for a second plot shown at the same time.
PlotFrame cornerPlotFrame(int width, int height, int slot, float xMin, float xMax, float yMin,
                          float yMax);

// One curve: samples evenly spaced from xMin to xMax, drawn in an RGB colour.
struct PlotSeries {
    std::string name;
    unsigned char red = 255, green = 255, blue = 255;
    std::vector<float> values;
};

}  // namespace water
