#include "chapters/06_fresnel_fog/optical_water.hpp"

#include "chapters/06_fresnel_fog/optics.hpp"
#include "common/app/ui.hpp"
#include "common/core/plot.hpp"

#include <glm/trigonometric.hpp>

#include <cmath>
#include <string>

namespace water {
namespace {

// F of the model in use, as the water shader computes it (fresnelWeight, surface.glsl).
float modelFresnel(FresnelModel model, float cosTheta, float n1, float n2, float constant) {
    switch (model) {
        case FresnelModel::Schlick:
            return schlickFresnelDirectional(cosTheta, n1, n2);
        case FresnelModel::Exact:
            return exactFresnel(cosTheta, n1, n2);
        case FresnelModel::Constant:
            return constant;
        case FresnelModel::Textbook:
            return textbookFresnel(cosTheta);
    }
    return constant;
}

}  // namespace

void OpticalWater::declare(Params& params) {
    LitWaves::declare(params);
    // From here on the light, the lookups, Fresnel and the caustics see the surface as it is
    // drawn (chapter 05 shows its normals four times steeper, to make them easy to see).
    params.setDefault("normals.strength", "1");
    params.addFloat("water.ior", &ior_, kIorWater, 1.0f, 2.5f,
                    "index of refraction n of the water (air is 1)");
    params.addChoice(
        "distortion.model", &distortionModel_, {"projective", "textbook"},
        DistortionModel::Projective,
        "move the lookups with the normal, or the floor's texture (the course paper's)");
    params.addFloat("distortion.strength", &distortion_, 0.04f, 0.0f, 0.2f,
                    "how far the lookups move per unit of tilt (screen widths)");
    params.addBool("distortion.fade", &fade_, true,
                   "no offset where the refraction shows something in front of the surface");
    params.addChoice("fresnel.model", &fresnelModel_, {"schlick", "exact", "constant", "textbook"},
                     FresnelModel::Schlick,
                     "F: Schlick from water.ior, the full equations, water.reflectivity, or the "
                     "textbook's curve");
    params.addChoice("fresnel.view", &fresnelView_, {"shaded", "weight"}, FresnelView::Shaded,
                     "the water, or F as grey (black 0, white 1)");
    params.addBool("fresnel.plot", &plot_, true, "plot F against the view angle").uniform = false;
    params.addChoice("fog.model", &fogModel_, {"off", "linear", "exp", "exp2"}, FogModel::Exp2,
                     "fog in the air: none, linear, exp(-d density), exp(-(d density)^2)");
    params.addColor("fog.color", &fogColor_, {0.78f, 0.74f, 0.88f},
                    "the course paper's light purple");
    params.addFloat("fog.start", &fogStart_, 10.0f, 0.0f, 200.0f, "linear: clear up to (m)");
    params.addFloat("fog.end", &fogEnd_, 60.0f, 0.0f, 200.0f, "linear: all fog from (m)");
    params.addFloat("fog.density", &fogDensity_, 0.03f, 0.0f, 0.5f, "exp, exp2: per metre");
    params.addFloat("fog.skyHeight", &skyHeight_, 0.15f, 0.0f, 1.0f,
                    "the sky fades into the fog below this height of a view direction");
    params.addChoice("underwater.model", &underwaterModel_, {"off", "fog", "beerLambert"},
                     UnderwaterModel::BeerLambert,
                     "in the water: nothing, exp fog, or per-channel absorption");
    // A well-kept pool's water is close to clear water: Pope and Fry's absorption as it is
    // (absorption 1), and the light it scatters towards the eye a sunlit cyan.
    params.addColor("underwater.fogColor", &waterFog_, {0.1f, 0.45f, 0.55f},
                    "the colour the water scatters back");
    params.addFloat("underwater.fogDensity", &waterDensity_, 0.15f, 0.0f, 2.0f, "fog: per metre");
    params.addFloat("underwater.absorption", &absorption_, 1.0f, 0.0f, 20.0f,
                    "beerLambert: times clear water's sigma (0.34, 0.057, 0.009 per m)");
}

void OpticalWater::setup(SetupContext& context) {
    LitWaves::setup(context);
    mapProgram_ = &shaders().load("common/fullscreen.vert", "06_fresnel_fog/height_map.frag");
    heightMap_.emplace(GL_R32F);
    triangle_.emplace();
}

ShaderDefines OpticalWater::shaderDefines() const {
    return LitWaves::shaderDefines()
        .set("DISTORTION_TEXTBOOK", distortionModel_ == DistortionModel::Textbook)
        .set("FOG_MODEL", fogModel_)
        .set("UNDERWATER_MODEL", underwaterModel_)
        .set("FRESNEL_MODEL", fresnelModel_);
}

void OpticalWater::beforePasses(const Frame& frame, GpuTimer& timer) {
    LitWaves::beforePasses(frame, timer);
    auto pass = timer.pass("heights");
    const NoiseSize size = heightSize();
    heightMap_->resize(size.width, size.height);
    heightMap_->color().setSampling(GL_LINEAR, GL_REPEAT);
    heightMap_->bind();
    glDisable(GL_DEPTH_TEST);
    mapProgram_->use();
    // What the water shows: the waves, or with waves.onWater off chapter 03's turbulence.
    mapProgram_->setTexture("heightVolume", volumeOnWater(), kHeightVolumeUnit);
    mapProgram_->set("sliceCoordinate", volumeCoordinateOnWater());
    mapProgram_->set("mapSize",
                     glm::vec2(static_cast<float>(size.width), static_cast<float>(size.height)));
    triangle_->draw();
    glEnable(GL_DEPTH_TEST);
    frame.bindTarget();
}

void OpticalWater::setPassUniforms(const Program& solids) const {
    LitWaves::setPassUniforms(solids);
    setNormalUniforms(solids);
    solids.setTexture("heightMap", heightMap(), kHeightMapUnit);
}

const Program& OpticalWater::waterProgram(const Frame& frame) {
    return shaders().load("04_sine_waves/water.vert", "06_fresnel_fog/water.frag",
                          shaderDefines().set("CAMERA_BELOW", cameraBelow(frame)));
}

void OpticalWater::setWaterUniforms(const Program& water, const Frame& frame) const {
    LitWaves::setWaterUniforms(water, frame);
    water.setTexture("heightMap", heightMap(), kHeightMapUnit);
    // What lies in front of the surface: the distortion's fade.
    water.setTexture("refractionDepth", refraction().depthTexture(), kRefractionDepthUnit);
    water.set("depthRange", glm::vec2(frame.camera->nearPlane, frame.camera->farPlane));
}

// F against the angle between the view and the normal, on the camera's side: the model in use,
// and Schlick beside the full equations.
void OpticalWater::overlay(const Frame& frame) {
    LitWaves::overlay(frame);
    if (!plot_) {
        return;
    }
    const bool below = cameraBelow(frame);
    const float n1 = below ? ior_ : kIorAir;
    const float n2 = below ? kIorAir : ior_;
    const int samples = 181;
    PlotSeries exact{"exact", 255, 255, 255, {}};
    PlotSeries schlick{"schlick", 100, 150, 255, {}};
    PlotSeries chosen{"in use", 255, 150, 60, {}};
    for (int i = 0; i < samples; ++i) {
        const float cosTheta =
            std::cos(glm::radians(90.0f * static_cast<float>(i) / static_cast<float>(samples - 1)));
        exact.values.push_back(exactFresnel(cosTheta, n1, n2));
        schlick.values.push_back(schlickFresnelDirectional(cosTheta, n1, n2));
        chosen.values.push_back(modelFresnel(fresnelModel_, cosTheta, n1, n2, reflectivity()));
    }
    const PlotFrame plot = cornerPlotFrame(frame.width, frame.height, 0, 0.0f, 90.0f, 0.0f, 1.0f);
    drawLinePlot(plot, {exact, schlick, chosen}, below ? "F below" : "F above");
}

}  // namespace water
