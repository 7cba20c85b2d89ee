// Chapter 03's lesson on the GPU: the noise volume (chapters/03_noise/noise.hpp makes it) as a
// 3D texture that repeats seamlessly, shown on chapter 02's water and, stage by stage, in four
// panels along the bottom of the screen (random, block, smooth, turbulence).
//
// Chapters 04-08 build on this class. What they may change: noiseRebuilt() is called after the
// volume's lattice was made again (a later chapter rebuilds what it made from it).
#pragma once

#include "chapters/02_reflection_refraction/pool_water.hpp"
#include "chapters/03_noise/fast_noise.hpp"
#include "chapters/03_noise/noise_texture.hpp"
#include "common/core/slices.hpp"
#include "common/gl/mesh.hpp"

#include <array>
#include <optional>
#include <string>

namespace water {

// The water pass reads the volume from this unit.
inline constexpr int kNoiseVolumeUnit = kFirstChapterTextureUnit;

class NoisyWater : public PoolWater {
  public:
    // Chapter 02's, then noise.size, .seed, .zoom, .slice, .onWater, .tiles, .panels; the
    // insets are off by default from here on.
    void declare(Params& params) override;
    void setup(SetupContext& context) override;
    // Rebuilds what a changed parameter invalidates: the volume (size, seed or zoom) or the
    // panels' slices (slice).
    void update(const Frame& frame) override;
    // The stages' names above the panels.
    void overlay(const Frame& frame) override;
    // Writes the turbulence as NRRD (floats, raw, little endian) to `path`, for ParaView or 3D
    // Slicer, and says so; nothing for an empty path.
    void exportNoise(const std::string& path) const;

  protected:
    // After the lattice was made again.
    virtual void noiseRebuilt() {}

    const Program& waterProgram(const Frame& frame) override;
    // sliceCoordinate and noiseVolume.
    void setWaterUniforms(const Program& water, const Frame& frame) const override;
    // Above the panels when they are shown.
    int insetsY(const Frame& frame) const override;
    // The four panels (noise.panels).
    void afterWater(const Frame& frame, GpuTimer& timer) override;

    // The random lattice the stages read: a later chapter streams its own volume from it.
    const RandomLattice& lattice() const { return random_; }
    // The turbulence, GL_REPEAT, linear. Made on first use after each rebuild: a later chapter
    // that samples it only for comparisons never pays for its 32 MiB otherwise.
    const Texture& noiseTexture() const;
    int noiseSize() const { return noise_.size; }
    int noiseSeed() const { return noise_.seed; }
    int zoom() const { return std::min(noise_.zoom, noise_.size); }
    float slice() const { return noise_.slice; }  // noise.slice, 0..1 through the volume
    float tiles() const { return noise_.tiles; }  // noise.tiles: repeats across the pool
    int sliceIndex() const;
    // The 3D texture coordinate of that slice: the centre of its texels, so the linear filter
    // reads exactly the slice the panels show.
    float sliceCoordinate() const;

    // Another volume's slice at `sliceCoordinate` in the last of the four places, a row above
    // the panels when they are shown (chapter 04's height volume), and its label.
    void drawVolumePanel(const Frame& frame, GpuTimer& timer, const Texture& volume,
                         float sliceCoordinate) const;
    void labelVolumePanel(const Frame& frame, const std::string& label) const;

  private:
    PanelRow rowAbovePanels(const Frame& frame) const;
    void buildVolume();
    void buildSlices();

    // Values come from declare(); the members only hold them.
    struct Settings {
        int size = 0;
        int seed = 0;
        int zoom = 0;
        float slice = 0.0f;
        float onWater = 0.0f;
        float tiles = 0.0f;
        bool panels = false;
    } noise_;
    struct Built {  // what the volume and the slices were made from
        int size = -1;
        int seed = -1;
        int zoom = -1;
        int slice = -1;
    } built_;
    unsigned seenRevision_ = 0;

    RandomLattice random_;
    // Made from random_ by noiseTexture(), so its cache: mutable.
    mutable std::optional<NoiseTexture> texture_;
    mutable bool textureBuilt_ = false;
    std::array<Texture, 3> slices_;
    std::optional<FullscreenTriangle> triangle_;
    std::array<const Program*, 2> stages_{};  // the slices' panels, the volume's
};

}  // namespace water
