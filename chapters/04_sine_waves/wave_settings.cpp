#include "chapters/04_sine_waves/wave_settings.hpp"

#include <string>

namespace water {

void WaveSettings::applyPreset() {
    const std::vector<Wave> chosen =
        wavePreset(wavePresetNames()[static_cast<std::size_t>(preset)]);
    count = static_cast<int>(chosen.size());
    for (std::size_t i = 0; i < waves.size(); ++i) {
        waves[i] = i < chosen.size() ? chosen[i] : Wave{};
    }
}

namespace {

void declareWave(Params& params, Wave& w, int index) {
    const std::string n = "wave" + std::to_string(index + 1) + ".";
    auto cpu = [](Param& p) { p.uniform = false; };
    cpu(params.addFloat(n + "amplitude", &w.amplitude, 0.0f, -1.0f, 1.0f, "A"));
    cpu(params.addFloat(n + "direction", &w.directionDegrees, 0.0f, -360.0f, 360.0f,
                        "theta, degrees: the crests travel along (cos, sin) in (x, z)"));
    cpu(params.addFloat(n + "spatialFrequency", &w.spatialFrequency, 1.0f, 0.0f, 8.0f,
                        "omega, radians per paper unit"));
    cpu(params.addFloat(n + "timeFrequency", &w.timeFrequency, 1.0f, 0.0f, 8.0f,
                        "phi, radians per second (a whole number in the volume)"));
    cpu(params.addFloat(n + "phase", &w.phase, 0.0f, -6.3f, 6.3f, "c, radians"));
    cpu(params.addFloat(n + "bias", &w.bias, 0.0f, -3.0f, 3.0f, "b, added before the power"));
    cpu(params.addInt(n + "exponent", &w.exponent, 1, 1, 6,
                      "p, a whole number, so a negative base is defined"));
}

}  // namespace

void declareWaveSettings(Params& params, WaveSettings& s, bool panelsByDefault) {
    Param& preset = params.addChoice("waves.preset", &s.preset, wavePresetNames(), 0,
                                     "a set of waves (writes wave1-8)");
    preset.uniform = false;
    preset.onChange = [&s] { s.applyPreset(); };
    params.addInt("waves.count", &s.count, 3, 1, kMaxWaves, "how many waves are summed").uniform =
        false;
    params
        .addFloat("waves.weight", &s.build.weight, 0.75f, 0.0f, 1.0f,
                  "0 = turbulence only, 1 = waves only, in the volume")
        .uniform = false;
    params
        .addFloat("waves.scale", &s.build.scale, 2.0f, 0.25f, 8.0f,
                  "paper units per metre: larger = shorter waves")
        .uniform = false;
    params
        .addBool("waves.tileable", &s.tileable, false,
                 "snap each wave to one that repeats across the pool")
        .uniform = false;
    params.addFloat("waves.height", &s.height, 0.25f, 0.0f, 0.5f,
                    "metres from the volume's lowest to its highest value");
    struct Switch {
        const char* name;
        bool* flag;
        bool fallback;
        const char* meaning;
    };
    const std::array<Switch, 6> switches = {
        {{"waves.onWater", &s.onWater, true,
          "the water shows the waves (off: chapter 03's turbulence, to compare)"},
         {"waves.animate", &s.animate, true, "time follows the clock (off: noise.slice)"},
         {"waves.displace", &s.displace, true, "draw the water as a grid moved by the waves"},
         {"waves.wireframe", &s.wireframe, false, "show the grid's lines"},
         {"waves.plot", &s.plot, panelsByDefault, "show the waves and their sum along a line"},
         {"waves.slicePanel", &s.slicePanel, panelsByDefault, "show the volume's slice at t"}}};
    for (const Switch& sw : switches) {
        params.addBool(sw.name, sw.flag, sw.fallback, sw.meaning).uniform = false;
    }
    params.addInt("waves.grid", &s.grid, 32, 8, 256, "cells along each side of the grid").uniform =
        false;
    for (int i = 0; i < kMaxWaves; ++i) {
        declareWave(params, s.waves[static_cast<std::size_t>(i)], i);
    }
    s.applyPreset();
}

}  // namespace water
