#include "common/core/plot.hpp"

#include "common/core/slices.hpp"

namespace water {

float PlotFrame::column(float x) const {
    return left + (x - xMin) / (xMax - xMin) * width;
}

float PlotFrame::row(float y) const {
    return top + (yMax - y) / (yMax - yMin) * height;
}

float PlotFrame::valueAtRow(float pixelRow) const {
    return yMax - (pixelRow - top) / height * (yMax - yMin);
}

PlotFrame cornerPlotFrame(int width, int height, int slot, float xMin, float xMax, float yMin,
                          float yMax) {
    constexpr int kTitleRoom = 20;  // the title's line above the plot
    const PanelRow row = panelRow(width, height, 4);
    const int plotWidth = (row.x[1] + row.size - row.x[0]) * 3 / 4;
    const int plotHeight = row.size * 3 / 5;
    const int top = row.y + kTitleRoom + slot * (plotHeight + kTitleRoom + 10);
    return {static_cast<float>(width - row.x[0] - plotWidth),
            static_cast<float>(top),
            static_cast<float>(plotWidth),
            static_cast<float>(plotHeight),
            xMin,
            xMax,
            yMin,
            yMax};
}

}  // namespace water
