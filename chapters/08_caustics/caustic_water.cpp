#include "chapters/08_caustics/caustic_water.hpp"

#include "chapters/07_animated_water/underwater_light.hpp"
#include "common/app/ui.hpp"
#include "common/core/mesh_data.hpp"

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
                     "the seed's light bands, or light gathered along refracted rays");
    params.addFloat("caustics.frequency", &frequency_, 8.0f, 1.0f, 32.0f,
                    "bands: w, the frequency of the pattern (the lookup at w p)");
    params.addFloat("caustics.sharpness", &sharpness_, 4.0f, 1.0f, 16.0f,
                    "bands: the seed's strength; larger = thinner bands");
    params.addFloat("caustics.intensity", &intensity_, 1.0f, 0.0f, 2.0f,
                    "bands: how much light they add; photons: 1 the light gathered as it is, 0 "
                    "flat water's even light");
    params.addColor("caustics.tint", &tint_, {1.0f, 1.0f, 1.0f},
                    "the caustics' colour (photons: of all the sunlight under the water)");
    params.addBool("caustics.shadows", &shadows_, true,
                   "photons: the floating objects block the light");
    params
        .addInt("caustics.grid", &grid_, 96, 16, 256,
                "photons: cells along each side of the grid sent down")
        .uniform = false;
    params
        .addPowerOfTwo("caustics.resolution", &resolution_, 256, 64, 1024,
                       "photons: texels along each side of the floor's texture")
        .uniform = false;
    params
        .addBool("caustics.compare", &compare_, false,
                 "split the screen: bands on the left, photons on the right")
        .uniform = false;
}

void CausticWater::setup(SetupContext& context) {
    AnimatedWater::setup(context);
    photons_ = &shaders().load("08_caustics/caustics.vert", "08_caustics/caustics.frag");
    // One float channel (scene.frag reads .r).
    causticsTarget_.emplace(GL_R32F);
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
    if (drawn_ == CausticsModel::Photons) {
        auto pass = timer.pass("caustics");
        drawPhotons();
        frame.bindTarget();
    }
}

ShaderDefines CausticWater::shaderDefines() const {
    return AnimatedWater::shaderDefines().set("CAUSTICS_PHOTONS", drawn_ == CausticsModel::Photons);
}

void CausticWater::setPassUniforms(const Program& solids) const {
    AnimatedWater::setPassUniforms(solids);
    solids.setTexture("causticsTexture", causticsTarget_->color(), kCausticsUnit);
    solids.set("poolWidth", poolWidth());
    setNet(solids);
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
    const std::vector<glm::vec4> spheres = boundingSpheres();
    for (std::size_t i = 0; i < spheres.size(); ++i) {  // the shader's objects[3]
        photons_->set("objects[" + std::to_string(i) + "]", spheres[i]);
    }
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
}

}  // namespace water
