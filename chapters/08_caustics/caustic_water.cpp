#include "chapters/08_caustics/caustic_water.hpp"

#include "chapters/07_animated_water/underwater_light.hpp"
#include "common/app/ui.hpp"
#include "common/core/mesh_data.hpp"
#include "common/gl/clip_distance.hpp"

#include <cmath>
#include <string>

namespace water {

std::vector<CameraView> CausticWater::views() {
    std::vector<CameraView> views = AnimatedWater::views();
    CameraView dive{"dive", {0.2f, 0.9f, 3.4f}, {-0.3f, 0.45f, 0.0f}};
    dive.path = [](double t) {
        const float y = 0.9f * static_cast<float>(std::sin(3.14159265358979 * (3.0 - t) / 6.0));
        return CameraView{"dive", {0.2f, y, 3.4f}, {-0.3f, y - 0.45f, 0.0f}};
    };
    views.insert(views.begin() + 2, dive);
    return views;
}

void CausticWater::declare(Params& params) {
    AnimatedWater::declare(params);
    params.addChoice("caustics.model", &model_, {"bands", "photons"}, CausticsModel::Photons,
                     "the course paper's light bands, or light gathered along refracted rays");
    params.addFloat("caustics.frequency", &frequency_, 8.0f, 1.0f, 32.0f,
                    "bands: w, the frequency of the pattern (the lookup at w p)");
    params.addFloat("caustics.sharpness", &sharpness_, 4.0f, 1.0f, 16.0f,
                    "bands: the course paper's strength; larger = thinner bands");
    params.addFloat("caustics.intensity", &intensity_, 1.0f, 0.0f, 2.0f,
                    "bands: how much light they add; photons: 1 the light gathered as it is, 0 "
                    "flat water's even light");
    params.addColor("caustics.tint", &tint_, {1.0f, 1.0f, 1.0f},
                    "the caustics' colour (photons: of all the sunlight under the water)");
    params.addBool("caustics.shadows", &shadows_, true,
                   "photons: what stands in the sun's way blocks their light");
    params
        .addInt("caustics.grid", &grid_, 96, 16, 256,
                "photons: cells along each side of the grid sent down")
        .uniform = false;
    params
        .addPowerOfTwo("caustics.resolution", &resolution_, 256, 64, 1024,
                       "photons: texels along each side of the floor's texture")
        .uniform = false;
    params
        .addBool("caustics.plot", &plot_, false, "bands: plot their light against the noise value")
        .uniform = false;
    params
        .addBool("caustics.compare", &compare_, false,
                 "split the screen: bands on the left, photons on the right")
        .uniform = false;
    params
        .addBool("shadows.sun", &sunShadows_, true,
                 "the sun's shadows: the solids block its light, above and under the water")
        .uniform = false;  // compiled in: SUN_SHADOWS
}

void CausticWater::setup(SetupContext& context) {
    AnimatedWater::setup(context);
    photons_ = &shaders().load("08_caustics/caustics.vert", "08_caustics/caustics.frag");
    depth_ = &shaders().load("02_reflection_refraction/scene.vert", "08_caustics/depth.frag");
    shadowAbove_.emplace(1024);
    shadowBelow_.emplace(512);
    causticsTarget_.emplace(kPhotonFormat);
    compareTarget_.emplace(GL_RGBA8);
}

void CausticWater::update(const Frame& frame) {
    AnimatedWater::update(frame);
    if (grid_ != gridBuilt_) {
        photonGrid_.emplace(makeGrid(poolWidth(), poolWidth(), grid_, grid_));
        gridBuilt_ = grid_;
    }
}

void CausticWater::render(const Frame& frame, GpuTimer& timer) {
    if (!compare_) {
        drawn_ = model_;
        AnimatedWater::render(frame, timer);
        return;
    }
    drawSideBySide(
        frame, *compareTarget_,
        [&](const Frame& left) {
            drawn_ = CausticsModel::Bands;
            AnimatedWater::render(left, timer);
        },
        [&](const Frame& right) {
            drawn_ = CausticsModel::Photons;
            AnimatedWater::render(right, timer);
        });
}

void CausticWater::beforePasses(const Frame& frame, GpuTimer& timer) {
    AnimatedWater::beforePasses(frame, timer);
    // The maps the scene's shadows read, and the photons' (caustics.shadows).
    if (sunShadows_ || (drawn_ == CausticsModel::Photons && shadows_)) {
        auto pass = timer.pass("shadows");
        drawShadows();
        frame.bindTarget();
    }
    if (drawn_ == CausticsModel::Photons) {
        auto pass = timer.pass("caustics");
        drawPhotons();
        frame.bindTarget();
    }
}

ShaderDefines CausticWater::shaderDefines() const {
    return AnimatedWater::shaderDefines()
        .set("CAUSTICS_PHOTONS", drawn_ == CausticsModel::Photons)
        .set("SUN_SHADOWS", sunShadows_);
}

void CausticWater::setPassUniforms(const Program& solids) const {
    AnimatedWater::setPassUniforms(solids);
    solids.setTexture("causticsTexture", causticsTarget_->color(), kCausticsUnit);
    solids.set("poolWidth", poolWidth());
    setNet(solids);
    setShadows(solids);
}

CausticNet CausticWater::net() const {
    const PoolLayout& layout = pool().layout();
    const glm::vec3 flatDown = refractedSunDirection(poolSunDirection(), {0.0f, 1.0f, 0.0f}, ior());
    return causticNet(layout.halfWidth, layout.floorY, layout.deckY - layout.floorY, flatDown);
}

void CausticWater::setNet(const Program& program) const {
    const CausticNet n = net();
    program.set("net.halfWidth", n.halfWidth);
    program.set("net.floorY", n.floorY);
    program.set("net.wallHeight", n.wallHeight);
    program.set("net.signs", n.signs);
}

void CausticWater::drawShadows() {
    const PoolLayout& layout = pool().layout();
    const glm::vec3 toSun = poolSunDirection();
    const glm::vec3 flatDown = refractedSunDirection(toSun, {0.0f, 1.0f, 0.0f}, ior());
    // From the sun: the pool, the deck around it and what stands on them, up to 2 m above the
    // deck. Under the water: the pool's water, floor to surface, along the refracted light.
    const float top = layout.deckY + 2.0f;
    const LightView above =
        lightView(toSun, {0.0f, 0.5f * (layout.floorY + top), 0.0f},
                  {layout.halfWidth + 3.0f, 0.5f * (top - layout.floorY), layout.halfWidth + 3.0f});
    const float depth = waterHeight() - layout.floorY;
    const LightView below =
        lightView(-flatDown, {0.0f, layout.floorY + 0.5f * depth, 0.0f},
                  {layout.halfWidth + 0.05f, 0.5f * depth + 0.05f, layout.halfWidth + 0.05f});
    shadowAboveMatrix_ = shadowTextureMatrix(above);
    shadowBelowMatrix_ = shadowTextureMatrix(below);

    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(2.0f, 4.0f);  // the depth a little further: no shadow of a face on itself
    shadowAbove_->bind();
    pool().drawDepth(*depth_, {above.view, above.projection, toSun * 100.0f,
                               glm::vec4(0.0f, 0.0f, 0.0f, 1.0f), std::nullopt});
    // Only what lies under the water stands in the light's way there.
    setClipDistance0(true);
    shadowBelow_->bind();
    pool().drawDepth(*depth_, {below.view, below.projection, -flatDown * 100.0f,
                               clipPlaneBelow(waterHeight(), 0.0f), std::nullopt});
    setClipDistance0(false);
    glDisable(GL_POLYGON_OFFSET_FILL);
}

void CausticWater::setShadows(const Program& program) const {
    program.setTexture("shadowAbove", shadowAbove_->depth(), kShadowAboveUnit);
    program.setTexture("shadowBelow", shadowBelow_->depth(), kShadowBelowUnit);
    program.set("shadowAboveMatrix", shadowAboveMatrix_);
    program.set("shadowBelowMatrix", shadowBelowMatrix_);
}

void CausticWater::drawPhotons() {
    causticsTarget_->resize(resolution_, resolution_);
    causticsTarget_->bind();
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);  // a cell may land turned over, past a focus
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE);
    photons_->use();
    photons_->setParams(params());
    photons_->set("sun.direction", poolSunDirection());
    photons_->set("poolWidth", poolWidth());
    photons_->set("heightMean", heightStats().mean);
    setNet(*photons_);
    const float texel = netSide(net()) / static_cast<float>(resolution_);
    photons_->set("texelArea", texel * texel);
    setShadows(*photons_);
    setNormalUniforms(*photons_);
    photons_->setTexture("heightMap", heightMap(), kHeightMapUnit);
    photonGrid_->draw();
    glDisable(GL_BLEND);
    glEnable(GL_CULL_FACE);
    glEnable(GL_DEPTH_TEST);
}

void CausticWater::overlay(const Frame& frame) {
    AnimatedWater::overlay(frame);
    if (compare_) {
        drawScreenLabel(8.0f, 8.0f, "bands");
        drawScreenLabel(static_cast<float>(frame.width / 2 + 8), 8.0f, "photons");
    }
    if (plot_) {
        drawBandPlot(frame);
    }
}

// The bands' light against the noise value over one period of the pattern (the course paper's
// figure of it): the paper's sharpness and the one in use.
void CausticWater::drawBandPlot(const Frame& frame) const {
    const int samples = 201;
    PlotSeries paper{"paper (4)", 255, 255, 255, {}};
    PlotSeries chosen{"in use", 255, 150, 60, {}};
    for (int i = 0; i < samples; ++i) {
        const float noise = static_cast<float>(i) / static_cast<float>(samples - 1);
        paper.values.push_back(lightBand(noise, kPaperBandSharpness));
        chosen.values.push_back(lightBand(noise, sharpness_));
    }
    const int slot = fresnelPlotShown() ? 1 : 0;
    drawLinePlot(cornerPlotFrame(frame.width, frame.height, slot, 0.0f, 1.0f, 0.0f, 1.0f),
                 {paper, chosen}, "bands by noise");
}

}  // namespace water
