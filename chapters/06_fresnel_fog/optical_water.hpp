// Chapter 06's lesson on the GPU, the course paper's section 5 on chapter 05's lit waves:
//   distortion: the reflection and refraction lookups move with the wave normal, except where
//               the refraction would show an object in front of the surface (its depth says);
//   Fresnel:    color = F * reflection + (1 - F) * refraction, F from water.ior by the view
//               angle; from below, total internal reflection past 48.6 degrees;
//   fog:        the sky fades into light purple below a height, the pool into the fog colour
//               with distance; under water a denser fog or Beer-Lambert absorption.
// From here on the surface's heights are read from a height map of the current time, drawn
// once a frame before the passes (a 2D fetch where chapter 05 makes a 3D one).
//
// Chapters 07-08 build on this class: the solids' programs of every pass get the normals'
// uniforms and the height map (setPassUniforms), so their steps of the scene shader can read
// the surface.
#pragma once

#include "chapters/05_wave_normals/lit_waves.hpp"

#include <glm/vec3.hpp>

#include <optional>

namespace water {

// The texture units of this chapter's passes: the refraction's depth in the water pass, the
// height map wherever the surface is read.
inline constexpr int kRefractionDepthUnit = kHeightVolumeUnit + 1;
inline constexpr int kHeightMapUnit = kRefractionDepthUnit + 1;

// The models of this chapter's settings (each a choice parameter).
enum class DistortionModel { Projective, Textbook };
enum class FresnelModel { Schlick, Exact, Constant, Textbook };
enum class FresnelView { Shaded, Weight };
enum class FogModel { Off, Linear, Exp, Exp2 };
enum class UnderwaterModel { Off, Fog, BeerLambert };

class OpticalWater : public LitWaves {
  public:
    // Chapter 05's, then water.ior, distortion.*, fresnel.*, fog.*, underwater.*.
    void declare(Params& params) override;
    void setup(SetupContext& context) override;
    // F against the view angle (fresnel.plot).
    void overlay(const Frame& frame) override;

  protected:
    // The height map of the current time.
    void beforePasses(const Frame& frame, GpuTimer& timer) override;
    std::string sceneFragment() const override { return "06_fresnel_fog/scene.frag"; }
    std::string skyFragment() const override { return "06_fresnel_fog/sky.frag"; }
    // The models are compiled in: DISTORTION_TEXTBOOK, FOG_MODEL, UNDERWATER_MODEL,
    // FRESNEL_MODEL (and for the water the camera's side, CAMERA_BELOW).
    ShaderDefines shaderDefines() const override;
    // The normals' uniforms and the height map, for the textbook distortion and what the
    // chapters after this one read.
    void setPassUniforms(const Program& solids) const override;
    const Program& waterProgram(const Frame& frame) override;
    void setWaterUniforms(const Program& water, const Frame& frame) const override;
    // The lookups move by at most a tilt of 0.5 times distortion.strength.
    float lookupReach() const override { return 0.5f * distortion_; }

    float ior() const { return ior_; }
    // Whether F's plot is shown (in the corner's first place: a later chapter's plot goes under).
    bool fresnelPlotShown() const { return plot_; }
    // The height map: the volume at the current time, one texel per volume texel, GL_LINEAR
    // and GL_REPEAT. Sampled bilinearly it gives what the volume sampled trilinearly at that
    // time gives.
    const Texture& heightMap() const { return heightMap_->color(); }

  private:
    // Values come from declare(); the members only hold them.
    float ior_ = 0.0f;
    DistortionModel distortionModel_ = DistortionModel::Projective;
    FresnelModel fresnelModel_ = FresnelModel::Schlick;
    FresnelView fresnelView_ = FresnelView::Shaded;
    float distortion_ = 0.0f;
    bool fade_ = false, plot_ = false;
    FogModel fogModel_ = FogModel::Off;
    UnderwaterModel underwaterModel_ = UnderwaterModel::Off;
    glm::vec3 fogColor_{0.0f}, waterFog_{0.0f};
    float fogStart_ = 0.0f, fogEnd_ = 0.0f, fogDensity_ = 0.0f, skyHeight_ = 0.0f;
    float waterDensity_ = 0.0f, absorption_ = 0.0f;

    const Program* mapProgram_ = nullptr;
    std::optional<Framebuffer> heightMap_;
    std::optional<FullscreenTriangle> triangle_;
};

}  // namespace water
