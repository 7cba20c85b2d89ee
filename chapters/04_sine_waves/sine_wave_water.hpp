// Chapter 04's lesson on the GPU: sine waves built into chapter 03's noise volume, whose third
// axis becomes time (texel = mix(turbulence, normalised wave sum, waves.weight) at t = z/D 2 pi),
// drawn on the water as brightness and, on a displaced grid, as geometry; the superposition
// plot and the volume's slice at the current time.
//
// Chapters 05-08 build on this class. What they may change: animationSpeed() (chapter 07's
// animation.speed), and heightsBuilding() / heightSliceBuilt() / heightsMoved(), which let a
// later chapter keep part of the volume on the CPU as it is built (chapter 07's floating
// objects read the water there).
#pragma once

#include "chapters/03_noise/noisy_water.hpp"
#include "chapters/04_sine_waves/wave_settings.hpp"
#include "chapters/04_sine_waves/wave_texture.hpp"
#include "chapters/04_sine_waves/waves.hpp"
#include "common/core/frame_clock.hpp"
#include "common/gl/mesh.hpp"

#include <optional>
#include <string>
#include <vector>

namespace water {

// The water pass reads the height volume where chapter 03 put the noise volume.
inline constexpr int kHeightVolumeUnit = kNoiseVolumeUnit;

class SineWaveWater : public NoisyWater {
  public:
    // Chapter 03's (its panels off by default), then waves.*, wave1.* ... wave8.* (the course
    // paper's three first: wave_settings.cpp).
    void declare(Params& params) override;
    void setup(SetupContext& context) override;
    // Builds the height volume the first time, and again when a wave or the mix changed or the
    // noise was rebuilt; moves the time (the clock, or noise.slice when waves.animate is off).
    void update(const Frame& frame) override;
    // The superposition plot and the slice panel's label.
    void overlay(const Frame& frame) override;
    // A section of the panel: each wave as set and as built (phi a whole number, and with
    // waves.tileable the direction and frequency that repeat across the pool).
    void showWavesAsBuilt() const;

  protected:
    // The waves' time per second of the clock.
    virtual float animationSpeed() const { return 1.0f; }
    // Before the height volume is built (again), with its size; then each finished slice (W x H
    // values, x fastest), from the threads that make them, several at once.
    virtual void heightsBuilding(NoiseSize size) { (void)size; }
    virtual void heightSliceBuilt(int z, const float* slice) {
        (void)z;
        (void)slice;
    }
    // Whether the volume must be built again although the waves did not change.
    virtual bool heightsMoved() const { return false; }

    void noiseRebuilt() override { noiseChanged_ = true; }
    const Program& waterProgram(const Frame& frame) override;
    // heightVolume, sliceCoordinate, heightMean, displaced, wireframe (in place of chapter 03's
    // noise: with waves.onWater off, chapter 03's turbulence and slice instead of the heights).
    void setWaterUniforms(const Program& water, const Frame& frame) const override;
    // The flat quad, or the displaced grid and, with waves.wireframe, its lines.
    void drawWaterSurface(const Program& water) const override;
    float surfaceReach() const override;
    // The volume's slice at the current time (waves.slicePanel), above the noise panels.
    void afterWater(const Frame& frame, GpuTimer& timer) override;

    // The waves as built (phi whole, snapped to the pool with waves.tileable), their settings.
    const std::vector<Wave>& waves() const { return built_.waves; }
    const WaveSettings& waveSettings() const { return settings_; }
    // The volume the water shows and its texture coordinate now: the height volume at the
    // current time, or with waves.onWater off chapter 03's turbulence at noise.slice.
    const Texture& volumeOnWater() const;
    float volumeCoordinateOnWater() const;
    // The height volume, and what it holds: its mean, least and greatest value.
    const Texture& heightTexture() const { return texture_->texture(); }
    const WaveTextureStats& heightStats() const { return stats_; }
    NoiseSize heightSize() const { return heightSize_; }
    // The waves' time, seconds, within their loop [0, 2 pi): what the shaders and the volume's
    // slice coordinate read.
    float time() const { return time_; }
    // The clock at animationSpeed(), not wrapped: what a simulation that runs on across the
    // loop reads (chapter 07's buoyancy). Infinite when the clock times the speed overflows.
    double clockTime() const { return clockTime_; }
    // The volume's texture coordinate of the current time (t / 2 pi, at a slice's centre).
    float timeCoordinate() const;
    // The texture coordinate of pool (x, z) at time t, as the shaders compute it.
    glm::vec3 textureCoordinate(float x, float z, float t) const;
    float heightScale() const { return settings_.height; }  // waves.height
    float scale() const { return settings_.build.scale; }   // paper units per metre
    bool displaced() const { return settings_.displace; }
    // Metres per paper unit of the wave sum in the drawn heights (analyticWaveNormal's scale).
    float waveHeightScale() const;
    // The waves as built, as the GLSL array `Wave waveList[kMaxWaves]` and `int waveCount`
    // (04_sine_waves/waves.glsl), on the current program.
    void setWaveUniforms(const Program& program) const;

  private:
    std::vector<Wave> wavesToBuild() const;
    void build();
    bool buildOutdated() const;

    // Values come from declare(); the members only hold them.
    WaveSettings settings_;

    struct Built {  // what the height volume was made from (nothing: not built yet)
        bool done = false;
        std::vector<Wave> waves;
        float weight = -1.0f, scale = -1.0f;
    } built_;
    bool noiseChanged_ = false;
    std::optional<NoiseTexture> texture_;  // the height volume: no copy of it on the CPU
    NoiseSize heightSize_{1, 1, 1};
    WaveTextureStats stats_;
    float time_ = 0.0f;
    double clockTime_ = 0.0;
    // The clock at animationSpeed(), wrapped into the loop and not: a change of speed does not
    // jump.
    ScaledClock loopClock_, clock_;
    int gridBuilt_ = -1;
    std::optional<Mesh> gridMesh_;
};

}  // namespace water
