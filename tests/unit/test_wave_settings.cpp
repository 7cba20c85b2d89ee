// The waves' parameters (chapters/04_sine_waves/wave_settings.hpp): what chapter 04 and the frozen
// WaveField declare.
#include "chapters/04_sine_waves/wave_settings.hpp"

#include <catch2/catch.hpp>

#include <algorithm>

using namespace water;

TEST_CASE("wave settings: the course paper's waves by default, the rest zero", "[waves][params]") {
    Params params;
    WaveSettings s;
    declareWaveSettings(params, s, /*panelsByDefault=*/false);
    const std::vector<Wave> paper = paperWaves();
    REQUIRE(s.count == static_cast<int>(paper.size()));
    for (std::size_t i = 0; i < paper.size(); ++i) {
        CHECK(s.waves[i].amplitude == paper[i].amplitude);
        CHECK(s.waves[i].directionDegrees == paper[i].directionDegrees);
        CHECK(s.waves[i].spatialFrequency == paper[i].spatialFrequency);
        CHECK(s.waves[i].timeFrequency == paper[i].timeFrequency);
    }
    CHECK(s.waves[paper.size()].amplitude == 0.0f);
    CHECK(s.build.weight == 0.75f);
    CHECK(s.height == 0.25f);
    CHECK(s.grid == 32);
    CHECK(s.onWater);
    CHECK_FALSE(s.plot);  // panelsByDefault
    CHECK_FALSE(s.slicePanel);
    // Only the height is a shader uniform.
    for (const Param& p : params.all()) {
        INFO(p.name);
        CHECK(p.uniform == (p.name == "waves.height"));
    }
}

TEST_CASE("wave settings: a preset writes the waves and their count", "[waves][params]") {
    Params params;
    WaveSettings s;
    declareWaveSettings(params, s, /*panelsByDefault=*/true);
    CHECK(s.plot);
    const std::vector<std::string>& names = wavePresetNames();
    REQUIRE(names.size() >= 2);
    params.set("wave1.amplitude", "0.9");
    params.set("waves.preset", names[1]);
    const std::vector<Wave> chosen = wavePreset(names[1]);
    CHECK(s.count == static_cast<int>(chosen.size()));
    CHECK(s.waves[0].amplitude == chosen[0].amplitude);
    for (std::size_t i = chosen.size(); i < s.waves.size(); ++i) {
        CHECK(s.waves[i].amplitude == 0.0f);
    }
    // Each wave's seven terms are parameters: wave8.exponent is the last.
    params.set("wave8.exponent", "3");
    CHECK(s.waves[7].exponent == 3);
    CHECK_THROWS_AS(params.set("wave9.amplitude", "0.1"), ParamError);
}
