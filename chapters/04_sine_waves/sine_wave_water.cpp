#include "chapters/04_sine_waves/sine_wave_water.hpp"

#include "chapters/04_sine_waves/wave_plot.hpp"
#include "common/app/ui.hpp"
#include "common/core/mesh_data.hpp"

#include <algorithm>
#include <cstdio>
#include <string>

namespace water {
namespace {

constexpr float kTwoPi = 6.28318530718f;

}  // namespace

void SineWaveWater::declare(Params& params) {
    NoisyWater::declare(params);
    params.setDefault("noise.panels", "off");
    // The noise is the heights from here on: it moves the surface, it no longer paints it.
    params.setDefault("noise.onWater", "0");
    declareWaveSettings(params, settings_, /*panelsByDefault=*/true);
}

void SineWaveWater::setup(SetupContext& context) {
    NoisyWater::setup(context);
    texture_.emplace();
    // No build here: the first update builds the volume, once, with what a later chapter's
    // setup asked for (heightsBuilding).
}

std::vector<Wave> SineWaveWater::wavesToBuild() const {
    std::vector<Wave> waves(settings_.waves.begin(), settings_.waves.begin() + settings_.count);
    for (Wave& w : waves) {
        w.timeFrequency = snapTimeFrequency(w.timeFrequency);
        if (settings_.tileable) {
            w = snapToTile(w, poolWidth(), settings_.build.scale).wave;
        }
    }
    return waves;
}

void SineWaveWater::build() {
    built_.waves = wavesToBuild();
    built_.weight = settings_.build.weight;
    built_.scale = settings_.build.scale;
    built_.done = true;
    noiseChanged_ = false;
    settings_.build.poolWidth = poolWidth();
    heightSize_ = lattice().size();
    heightsBuilding(heightSize_);
    // Texel = mix(turbulence, (wave sum - min) / (max - min), weight), t = z / D * 2 pi: the
    // turbulence streamed from the noise's lattice, each slice mixed on its way.
    stats_ = buildWaveTexture(*texture_, lattice(), zoom(), built_.waves, settings_.build,
                              [this](int z, float* slice) { heightSliceBuilt(z, slice); });
}

bool SineWaveWater::buildOutdated() const {
    return !built_.done || noiseChanged_ || wavesToBuild() != built_.waves ||
           settings_.build.weight != built_.weight || settings_.build.scale != built_.scale ||
           heightsMoved();
}

void SineWaveWater::update(const Frame& frame) {
    NoisyWater::update(frame);
    if (buildOutdated()) {
        build();
    }
    // Wrapped into the loop in double precision before it becomes a float: any finite --time
    // gives the water of that time.
    clockTime_ = settings_.animate ? clock_.at(frame.time, animationSpeed()) : slice() * kTwoPi;
    time_ = settings_.animate ? static_cast<float>(loopClock_.atPeriodic(
                                    frame.time, animationSpeed(), kWavePeriodSeconds))
                              : slice() * kTwoPi;
    if (settings_.grid != gridBuilt_) {
        gridMesh_.emplace(makeGrid(poolWidth(), poolWidth(), settings_.grid, settings_.grid));
        gridBuilt_ = settings_.grid;
    }
}

float SineWaveWater::surfaceReach() const {
    // The surface moves from height * (min - mean) to height * (max - mean) about the plane.
    return settings_.displace
               ? settings_.height * std::max(stats_.max - stats_.mean, stats_.mean - stats_.min)
               : 0.0f;
}

glm::vec3 SineWaveWater::textureCoordinate(float x, float z, float t) const {
    return {(x / poolWidth() + 0.5f) * tiles(), (z / poolWidth() + 0.5f) * tiles(),
            waveVolumeSliceCoordinate(t, heightSize_.depth)};
}

float SineWaveWater::timeCoordinate() const {
    return waveVolumeSliceCoordinate(time_, heightSize_.depth);
}

float SineWaveWater::waveHeightScale() const {
    return waveVolumeHeightScale(built_.waves, settings_.build, settings_.height);
}

const Program& SineWaveWater::waterProgram(const Frame& /*frame*/) {
    return shaders().load("04_sine_waves/water.vert", "04_sine_waves/water.frag", shaderDefines());
}

// waves.onWater off: chapter 03's turbulence at noise.slice, for comparison.
const Texture& SineWaveWater::volumeOnWater() const {
    return settings_.onWater ? heightTexture() : noiseTexture();
}

float SineWaveWater::volumeCoordinateOnWater() const {
    return settings_.onWater ? timeCoordinate() : sliceCoordinate();
}

void SineWaveWater::setWaterUniforms(const Program& water, const Frame& /*frame*/) const {
    water.set("sliceCoordinate", volumeCoordinateOnWater());
    water.set("heightMean", stats_.mean);
    water.set("displaced", settings_.displace);
    water.set("wireframe", false);
    water.setTexture("heightVolume", volumeOnWater(), kHeightVolumeUnit);
}

void SineWaveWater::setWaveUniforms(const Program& program) const {
    for (std::size_t i = 0; i < built_.waves.size(); ++i) {
        const Wave& w = built_.waves[i];
        const std::string at = "waveList[" + std::to_string(i) + "].";
        program.set(at + "amplitude", w.amplitude);
        program.set(at + "directionDegrees", w.directionDegrees);
        program.set(at + "spatialFrequency", w.spatialFrequency);
        program.set(at + "timeFrequency", w.timeFrequency);
        program.set(at + "phase", w.phase);
        program.set(at + "bias", w.bias);
        program.set(at + "exponent", w.exponent);
    }
    program.set("waveCount", static_cast<int>(built_.waves.size()));
}

void SineWaveWater::drawWaterSurface(const Program& water) const {
    if (!settings_.displace) {
        NoisyWater::drawWaterSurface(water);
        return;
    }
    glDisable(GL_CULL_FACE);  // seen from above and from below
    gridMesh_->draw();
    if (settings_.wireframe) {
        water.set("wireframe", true);
        gridMesh_->drawEdges();  // the lines in front of the surface they lie on
        water.set("wireframe", false);
    }
    glEnable(GL_CULL_FACE);
}

void SineWaveWater::afterWater(const Frame& frame, GpuTimer& timer) {
    NoisyWater::afterWater(frame, timer);
    if (settings_.slicePanel) {
        drawVolumePanel(frame, timer, heightTexture(), timeCoordinate());
    }
}

void SineWaveWater::overlay(const Frame& frame) {
    NoisyWater::overlay(frame);
    if (settings_.plot) {
        drawLinePlot(superpositionFrame(frame.width, frame.height, built_.waves, poolWidth()),
                     superpositionSeries(built_.waves, poolWidth(), settings_.build.scale, time_),
                     "t = " + std::to_string(time_).substr(0, 4) + " s");
    }
    if (settings_.slicePanel) {
        labelVolumePanel(frame, "height volume");
    }
}

void SineWaveWater::showWavesAsBuilt() const {
    if (!panelSection("waves as built")) {
        return;
    }
    for (std::size_t i = 0; i < built_.waves.size(); ++i) {
        const Wave& asSet = settings_.waves[i];
        const Wave& built = built_.waves[i];
        char line[160];
        std::snprintf(
            line, sizeof line, "wave%zu: theta %.1f -> %.1f, omega %.3f -> %.3f, phi %.2f -> %.0f",
            i + 1, static_cast<double>(asSet.directionDegrees),
            static_cast<double>(built.directionDegrees),
            static_cast<double>(asSet.spatialFrequency),
            static_cast<double>(built.spatialFrequency), static_cast<double>(asSet.timeFrequency),
            static_cast<double>(built.timeFrequency));
        panelText(line);
    }
}

}  // namespace water
