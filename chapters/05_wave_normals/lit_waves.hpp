// Chapter 05's lesson on the GPU: the surface normal estimated from chapter 04's height volume
// at each point and time (shaders/05_wave_normals/normals.glsl; its C++ twins in
// height_normals.hpp), and the water lit by the sun with chapter 01's ADS terms, so that glints
// run along the waves. Debug views show the normal as a colour and its angular error as heat.
//
// Chapters 06-08 build on this class: they read the normals' uniforms (setNormalUniforms) in
// their own passes, and the method and the view come with shaderDefines().
#pragma once

#include "chapters/04_sine_waves/sine_wave_water.hpp"

#include <vector>

namespace water {

// How the normal is estimated (normals.method), and what the water shows (normals.view).
enum class NormalsMethod { ThreePoint, Forward, Central, Analytic };
enum class NormalsView { Shaded, Normals, Error };

class LitWaves : public SineWaveWater {
  public:
    // The pool's views, and two for looking at the water itself: `top`, straight down on the
    // pool, where a pixel is a point of the surface, and `up`, from the pool floor towards the
    // sun, as it is seen through the surface.
    static std::vector<CameraView> views();

    // Chapter 04's (its plot and slice panel off by default), then normals.method, .step,
    // .strength, .view, .errorScale; lighting.specular, .shininess, .diffuse.
    void declare(Params& params) override;
    // The legend of the normal and error views.
    void overlay(const Frame& frame) override;

  protected:
    // The method and the view are compiled in (NORMALS_METHOD, NORMALS_VIEW), so that a pixel
    // pays only for the taps of the method in use.
    ShaderDefines shaderDefines() const override;
    const Program& waterProgram(const Frame& frame) override;
    void setWaterUniforms(const Program& water, const Frame& frame) const override;

    // What the estimates read, on the current program: the volume as heights in metres, seen
    // normals.strength times steeper (field.*), and the waves the volume was built from for the
    // exact normal (waveList, waveCount, waveScale, waveHeightScale, time).
    void setNormalUniforms(const Program& program) const;
    float normalsStrength() const { return strength_; }

  private:
    // Values come from declare(); the members only hold them.
    NormalsMethod method_ = NormalsMethod::ThreePoint;
    NormalsView view_ = NormalsView::Shaded;
    float step_ = 0.0f, strength_ = 0.0f, errorScale_ = 0.0f;
    float specular_ = 0.0f, shininess_ = 0.0f, diffuse_ = 0.0f;
};

}  // namespace water
