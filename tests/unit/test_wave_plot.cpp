// Chapter 04's superposition plot (chapters/04_sine_waves/wave_plot.hpp).
#include "chapters/04_sine_waves/wave_plot.hpp"

#include <catch2/catch.hpp>

using namespace water;
using Approx = Catch::Detail::Approx;

TEST_CASE("wave plot: each wave along z = 0 and their sum", "[waves][plot]") {
    const std::vector<Wave> waves = paperWaves();
    const float poolWidth = 8.0f, scale = 2.0f, t = 1.25f;
    const auto series = superpositionSeries(waves, poolWidth, scale, t, 9);
    REQUIRE(series.size() == waves.size() + 1);
    CHECK(series[0].name == "W1");
    CHECK(series.back().name == "sum");
    for (int k = 0; k < 9; ++k) {
        const float x = -4.0f + static_cast<float>(k);  // 9 samples over [-4, 4]
        float sum = 0.0f;
        for (std::size_t i = 0; i < waves.size(); ++i) {
            const float h = waveHeight(waves[i], scale * x, 0.0f, t);
            CHECK(series[i].values[static_cast<std::size_t>(k)] == Approx(h).margin(1e-6));
            sum += h;
        }
        CHECK(series.back().values[static_cast<std::size_t>(k)] == Approx(sum).margin(1e-5));
    }
    // The waves are told apart by colour.
    CHECK((series[0].red != series[1].red || series[0].green != series[1].green));
}

TEST_CASE("wave plot: the frame fits the image's top right and every curve", "[waves][plot]") {
    const std::vector<Wave> waves = paperWaves();
    const PlotFrame f = superpositionFrame(1280, 720, waves, 8.0f);
    CHECK(f.left > 640.0f);  // the right half
    CHECK(f.left + f.width < 1280.0f);
    CHECK(f.top > 0.0f);
    CHECK(f.top + f.height < 360.0f);  // the top half
    CHECK(f.xMin == -4.0f);
    CHECK(f.xMax == 4.0f);
    for (const PlotSeries& s : superpositionSeries(waves, 8.0f, 2.0f, 0.7f)) {
        for (float v : s.values) {
            CHECK(v >= f.yMin - 1e-5f);
            CHECK(v <= f.yMax + 1e-5f);
        }
    }
}
