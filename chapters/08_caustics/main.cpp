// Chapter 08 - Caustics, and the complete scene
//
// The seed's section 7: light bands on what lies under the water, and section 8: every
// technique of the course together, seen from above and from below. Two caustics models:
//   bands:   lightBand = (1 - |sin(2 pi noise(w p))|)^sharpness, w = 8, sharpness 4, looked up
//            where the refracted sun ray through the point meets the moving surface;
//   photons: a grid over the surface sends its light along the refracted rays to the floor;
//            each cell gathers (its area) / (the area it lands on) into a floor texture.
// caustics.compare shows the two side by side; the view "dive" goes down through the surface.
//
// Read with: docs/08_caustics.md
// New since chapter 07: common/core/caustics.cpp (the bands and the area ratio, tested for
// energy), caustics.vert and caustics.frag (the photon pass), the caustics in scene.frag.
// Chapter 07's animation, light and floating are called from common/scene/animated_water.cpp.

#include "common/app/app.hpp"
#include "common/app/ui.hpp"
#include "common/core/mesh_data.hpp"
#include "common/scene/animated_water.hpp"
#include "common/scene/noise_field.hpp"
#include "common/scene/water_optics.hpp"
#include "common/scene/water_world.hpp"
#include "common/scene/wave_field.hpp"
#include "common/scene/wave_normals.hpp"

#include <optional>
#include <string>
#include <vector>

namespace {

class Caustics : public water::Chapter {
  public:
    water::ChapterInfo info() const override {
        std::vector<water::CameraView> views = water::AnimatedWater::views();
        views.insert(views.begin() + 2, water::poolDiveView());  // after above and below
        return {"08_caustics",
                "08 Caustics",
                "Caustics - the seed's light bands and light gathered along refracted rays - and "
                "the complete scene, above and below.",
                views,
                {},
                {{"caustics.model=bands", "caustics.intensity=0", "caustics.compare=off"}, ""}};
    }

    void declare(water::Params& params) override {
        world_.declare(params);
        // The finished scene's own choice, made by looking (docs/08_caustics.md, "What it costs").
        params.setDefault("passes.reflectionScale", "0.4");
        params.setDefault("passes.refractionScale", "0.4");
        optics_.declareIor(params);
        noise_.declare(params, /*panelsByDefault=*/false);
        waves_.declare(params, /*panelsByDefault=*/false);
        normals_.declare(params);
        optics_.declare(params, /*plotByDefault=*/false);
        animated_.declare(params);
        params.addChoice("caustics.model", &model_, {"bands", "photons"}, 0,
                         "the seed's light bands, or light gathered along refracted rays");
        params.addFloat("caustics.frequency", &frequency_, 8.0f, 1.0f, 32.0f,
                        "bands: w, the frequency of the pattern (the lookup at w p)");
        params.addFloat("caustics.sharpness", &sharpness_, 4.0f, 1.0f, 16.0f,
                        "bands: the seed's strength; larger = thinner bands");
        params.addFloat("caustics.intensity", &intensity_, 0.6f, 0.0f, 2.0f,
                        "how much light the caustics add");
        params.addColor("caustics.tint", &tint_, {0.85f, 1.0f, 0.95f}, "the caustics' colour");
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
        params_ = &params;
    }

    void setup(water::SetupContext& context) override {
        water::WorldShaders files;
        files.sceneFragment = "scene.frag";  // this chapter's: the caustics
        files.skyFragment = "common/optics/sky.frag";
        world_.setup(context.shaders, files);
        noise_.setup(context.shaders);
        waves_.setup(context.shaders, world_, noise_);
        animated_.setup(world_, waves_);
        shaders_ = &context.shaders;
        photons_ = &context.shaders.load("caustics.vert", "caustics.frag");
        // What the scene's caustics read: the floor's texture, where the floor is, the time;
        // and chapter 06's and 07's: the normals and the heights.
        world_.setSceneUniforms([this](const water::Program& scene) {
            optics_.setPassUniforms(scene, world_, noise_, waves_, normals_);
            causticsTarget_->color().bind(4);
            scene.set("causticsTexture", 4);
            scene.set("poolWidth", 2.0f * world_.pool().layout().halfWidth);
            scene.set("floorY", world_.pool().layout().floorY);
        });
        // One float channel (scene.frag reads .r): llvmpipe blends it faster than four halves.
        causticsTarget_.emplace(GL_R32F);
        compareTarget_.emplace(GL_RGBA8);
    }

    void update(const water::Frame& frame) override {
        animated_.beforeWaves(waves_);
        const bool noiseRebuilt = noise_.update();
        waves_.update(frame, noise_, noiseRebuilt, world_);
        animated_.moveObjects(world_, waves_);
        if (grid_ != gridBuilt_) {
            const float w = 2.0f * world_.pool().layout().halfWidth;
            photonGrid_.emplace(water::makeGrid(w, w, grid_, grid_));
            gridBuilt_ = grid_;
        }
    }

    void render(const water::Frame& frame, water::GpuTimer& timer) override {
        waves_.drawHeightMap(frame, noise_, timer);  // the heights now, read by every pass
        if (!compare_) {
            drawScene(frame, timer, model_);
            return;
        }
        // The same frame twice, bands on the left and photons on the right.
        water::drawSideBySide(
            frame, *compareTarget_, [&](const water::Frame& left) { drawScene(left, timer, 0); },
            [&](const water::Frame& right) { drawScene(right, timer, 1); });
    }

    void overlay(const water::Frame& frame) override {
        noise_.overlay(frame);
        waves_.overlay(frame, noise_);
        normals_.overlay(frame);
        optics_.overlay(frame, world_);
        if (compare_) {
            water::drawScreenLabel(8.0f, 8.0f, "bands");
            water::drawScreenLabel(static_cast<float>(frame.width / 2 + 8), 8.0f, "photons");
        }
    }

  private:
    // The frame with one caustics model (0 bands, 1 photons).
    void drawScene(const water::Frame& frame, water::GpuTimer& timer, int model) {
        if (model == 1) {
            auto pass = timer.pass("caustics");
            drawPhotons();
            frame.bindTarget();
        }
        // The variants, with the caustics' model compiled in (the comparison changes it).
        const water::Program& surface = optics_.loadVariants(
            *shaders_, world_, normals_, world_.cameraBelow(frame),
            animated_.defines() + "#define CAUSTICS_PHOTONS " + std::to_string(model) + "\n");
        world_.drawPasses(frame, timer);
        optics_.drawWater(frame, timer, world_, noise_, waves_, normals_, surface);
        world_.drawSky(frame, timer);
        world_.drawInsets(frame, timer, noise_.insetsY(frame));
        noise_.drawPanels(frame, timer);
        waves_.drawPanel(frame, timer, noise_);
    }

    // The photon pass: the grid's cells, landed on the floor, add up in the floor's texture.
    void drawPhotons() {
        causticsTarget_->resize(resolution_, resolution_);
        causticsTarget_->bind();
        glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT);
        glDisable(GL_DEPTH_TEST);
        glDisable(GL_CULL_FACE);  // a cell may land turned over, past a focus
        glEnable(GL_BLEND);
        glBlendFunc(GL_ONE, GL_ONE);
        photons_->use();
        photons_->setParams(*params_);
        photons_->set("sun.direction", water::poolSunDirection());
        const float poolWidth = 2.0f * world_.pool().layout().halfWidth;
        photons_->set("poolWidth", poolWidth);
        photons_->set("floorY", world_.pool().layout().floorY);
        photons_->set("heightMean", waves_.mean());
        const float texel = poolWidth / static_cast<float>(resolution_);
        photons_->set("texelArea", texel * texel);
        const std::vector<glm::vec4> spheres = animated_.boundingSpheres();
        for (std::size_t i = 0; i < spheres.size(); ++i) {  // the shader's objects[3]
            photons_->set("objects[" + std::to_string(i) + "]", spheres[i]);
        }
        normals_.setUniforms(*photons_, world_, noise_, waves_);
        waves_.heightMap().bind(5);
        photons_->set("heightMap", 5);
        photonGrid_->draw();
        glDisable(GL_BLEND);
        glEnable(GL_CULL_FACE);
        glEnable(GL_DEPTH_TEST);
    }

    // Values come from declare(); the members only hold them.
    int model_ = 0, grid_ = 0, resolution_ = 0;
    float frequency_ = 0.0f, sharpness_ = 0.0f, intensity_ = 0.0f;
    glm::vec3 tint_{0.0f};
    bool shadows_ = false, compare_ = false;

    int gridBuilt_ = -1;
    water::WaterWorld world_;
    water::NoiseField noise_;
    water::WaveField waves_;
    water::WaveNormals normals_;
    water::WaterOptics optics_;
    water::ShaderLibrary* shaders_ = nullptr;
    water::AnimatedWater animated_;
    const water::Params* params_ = nullptr;
    const water::Program* photons_ = nullptr;
    std::optional<water::Mesh> photonGrid_;
    std::optional<water::Framebuffer> causticsTarget_, compareTarget_;
};

}  // namespace

int main(int argc, char** argv) {
    return water::run<Caustics>(argc, argv);
}
