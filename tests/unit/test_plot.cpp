// The plot frame's mapping between values and pixels (common/core/plot.hpp).
#include "common/core/plot.hpp"

#include <catch2/catch.hpp>

using namespace water;
using Approx = Catch::Detail::Approx;

TEST_CASE("plot: values map to pixels with yMax at the top, and back", "[plot]") {
    PlotFrame f;
    f.left = 10.0f;
    f.top = 200.0f;
    f.width = 300.0f;
    f.height = 100.0f;
    f.xMin = -4.0f;
    f.xMax = 4.0f;
    f.yMin = 0.0f;
    f.yMax = 1.5f;
    CHECK(f.column(-4.0f) == Approx(10.0f));
    CHECK(f.column(4.0f) == Approx(310.0f));
    CHECK(f.column(0.0f) == Approx(160.0f));
    CHECK(f.row(1.5f) == Approx(200.0f));  // the top edge
    CHECK(f.row(0.0f) == Approx(300.0f));  // the bottom edge
    CHECK(f.row(0.75f) == Approx(250.0f));
    for (float y : {0.0f, 0.3f, 1.2f}) {
        CHECK(f.valueAtRow(f.row(y)) == Approx(y).margin(1e-6));
    }
}

TEST_CASE("plot: the corner's places at 640x360, the first over the second", "[plot]") {
    // panelRow(640, 360, 4): margin 6, places of 144 at x = 6, 156, ...: 220 wide, 86 high.
    const PlotFrame first = cornerPlotFrame(640, 360, 0, 0.0f, 90.0f, 0.0f, 1.0f);
    CHECK(first.left == 414.0f);
    CHECK(first.top == 26.0f);
    CHECK(first.width == 220.0f);
    CHECK(first.height == 86.0f);
    CHECK(first.xMax == 90.0f);
    const PlotFrame second = cornerPlotFrame(640, 360, 1, 0.0f, 1.0f, 0.0f, 1.0f);
    CHECK(second.left == first.left);
    CHECK(second.top == 142.0f);  // under the first and its title: 26 + 86 + 30
    CHECK(second.top > first.top + first.height + 20.0f);
}
