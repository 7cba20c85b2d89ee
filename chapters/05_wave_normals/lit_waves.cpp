#include "chapters/05_wave_normals/lit_waves.hpp"

#include "common/app/ui.hpp"

#include <string>

namespace water {

std::vector<CameraView> LitWaves::views() {
    std::vector<CameraView> views = SineWaveWater::views();
    views.push_back({"top", {0.0f, 7.0f, 0.01f}, {0.0f, 0.0f, 0.0f}});
    views.push_back({"up", {-0.6f, -1.75f, 1.6f}, {-0.8f, 0.0f, 0.9f}});
    return views;
}

void LitWaves::declare(Params& params) {
    SineWaveWater::declare(params);
    params.setDefault("waves.plot", "off");
    params.setDefault("waves.slicePanel", "off");
    params.addChoice("normals.method", &method_, {"threePoint", "forward", "central", "analytic"},
                     NormalsMethod::ThreePoint, "how the normal is estimated from the heights");
    params.addFloat("normals.step", &step_, 1.0f, 0.25f, 8.0f,
                    "epsilon: the distance to the neighbours, in texels");
    params.addFloat("normals.strength", &strength_, 4.0f, 0.0f, 16.0f,
                    "the height scale the normals see (1 = the heights as drawn)");
    params.addChoice("normals.view", &view_, {"shaded", "normals", "error"}, NormalsView::Shaded,
                     "the lit water, the normal as a colour, or its error as heat");
    params.addFloat("normals.errorScale", &errorScale_, 5.0f, 0.1f, 45.0f,
                    "degrees of error shown white in the error view (waves alone)");
    params.addFloat("lighting.specular", &specular_, 1.0f, 0.0f, 4.0f,
                    "k_s: how bright the sun's glints are");
    params.addFloat("lighting.shininess", &shininess_, 400.0f, 1.0f, 2000.0f,
                    "the Blinn-Phong exponent: larger = smaller, sharper glints");
    params.addFloat("lighting.diffuse", &diffuse_, 1.0f, 0.0f, 1.0f,
                    "how much the water's own colour follows N.L");
}

ShaderDefines LitWaves::shaderDefines() const {
    return SineWaveWater::shaderDefines().set("NORMALS_METHOD", method_).set("NORMALS_VIEW", view_);
}

const Program& LitWaves::waterProgram(const Frame& /*frame*/) {
    return shaders().load("04_sine_waves/water.vert", "05_wave_normals/water.frag",
                          shaderDefines());
}

void LitWaves::setWaterUniforms(const Program& water, const Frame& frame) const {
    SineWaveWater::setWaterUniforms(water, frame);
    setNormalUniforms(water);
}

void LitWaves::setNormalUniforms(const Program& program) const {
    program.set("field.poolWidth", poolWidth() / tiles());
    program.set("field.heightScale", heightScale() * strength_);
    program.set("field.mean", heightStats().mean);
    program.set("field.slice", timeCoordinate());
    setWaveUniforms(program);
    program.set("waveScale", scale());
    program.set("waveHeightScale", waveHeightScale() * strength_);
    program.set("time", time());
}

void LitWaves::overlay(const Frame& frame) {
    SineWaveWater::overlay(frame);
    if (view_ == NormalsView::Error) {
        auto degrees = [](float v) { return std::to_string(v).substr(0, 4); };
        drawScreenLabel(8.0f, 8.0f,
                        "angle to the exact normal: black 0, red " + degrees(errorScale_ / 3.0f) +
                            ", yellow " + degrees(errorScale_ * 2.0f / 3.0f) + ", white " +
                            degrees(errorScale_) + " degrees or more");
    } else if (view_ == NormalsView::Normals) {
        drawScreenLabel(8.0f, 8.0f, "normal (x, y, z) as (r, g, b) = n / 2 + 1/2");
    }
}

}  // namespace water
