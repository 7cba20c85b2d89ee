#include "chapters/04_sine_waves/wave_plot.hpp"

#include <algorithm>
#include <array>
#include <string>

namespace water {

std::vector<PlotSeries> superpositionSeries(const std::vector<Wave>& waves, float poolWidth,
                                            float scale, float t, int samples) {
    static constexpr std::array<std::array<unsigned char, 3>, kMaxWaves> kColours = {
        {{255, 90, 90},
         {90, 230, 90},
         {100, 150, 255},
         {240, 220, 60},
         {230, 90, 230},
         {80, 220, 220},
         {255, 150, 60},
         {170, 170, 170}}};
    std::vector<PlotSeries> series;
    PlotSeries sum{"sum", 255, 255, 255, std::vector<float>(static_cast<std::size_t>(samples))};
    for (std::size_t i = 0; i < waves.size(); ++i) {
        const auto& c = kColours[i % kColours.size()];
        PlotSeries s{"W" + std::to_string(i + 1), c[0], c[1], c[2], {}};
        for (int k = 0; k < samples; ++k) {
            const float x =
                (static_cast<float>(k) / static_cast<float>(samples - 1) - 0.5f) * poolWidth;
            s.values.push_back(waveHeight(waves[i], scale * x, 0.0f, t));
            sum.values[static_cast<std::size_t>(k)] += s.values.back();
        }
        series.push_back(std::move(s));
    }
    series.push_back(std::move(sum));
    return series;
}

PlotFrame superpositionFrame(int width, int height, const std::vector<Wave>& waves,
                             float poolWidth) {
    WaveRange range = waveSumRange(waves);
    for (const Wave& w : waves) {
        range.min = std::min(range.min, waveRange(w).min);
        range.max = std::max(range.max, waveRange(w).max);
    }
    const float half = 0.5f * poolWidth;
    return cornerPlotFrame(width, height, 0, -half, half, range.min, range.max);
}

}  // namespace water
