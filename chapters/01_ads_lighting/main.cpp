// Chapter 01 - ADS lighting
//
// Objects on a ground plane, lit per fragment by one point light with the ADS model:
//   I = I_global*k_a + I_light*k_d*max(N.L, 0) + I_light*k_s*max(R.V, 0)^alpha
// Each object has a material from the classic published table; each term can be shown
// alone; Phong (R.V) and Blinn-Phong (N.H) can be compared.
//
// Read with: docs/01_ads_lighting.md
// The lighting functions: shaders/common/lighting.glsl (GLSL) and common/core/lighting.cpp (C++).
// New in this chapter: everything - it is the first one.

#include "common/app/app.hpp"
#include "common/core/lighting.hpp"
#include "common/gl/mesh.hpp"
#include "common/scene/object_uniforms.hpp"

#include <glm/gtc/matrix_transform.hpp>
#include <glm/trigonometric.hpp>

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace {

std::vector<std::string> materialNames() {
    std::vector<std::string> names;
    for (const water::Material& m : water::materialPresets()) {
        names.emplace_back(m.name);
    }
    return names;
}

int materialIndex(const char* name) {
    const auto& presets = water::materialPresets();
    for (std::size_t i = 0; i < presets.size(); ++i) {
        if (presets[i].name == name) {
            return static_cast<int>(i);
        }
    }
    return 0;
}

class AdsLighting : public water::Chapter {
  public:
    water::ChapterInfo info() const override {
        return {"01_ads_lighting",
                "01 ADS lighting",
                "Ambient + diffuse + specular (Phong) lighting from one point light, with "
                "material presets.",
                {{"front", {0.0f, 2.4f, 6.8f}, {0.0f, 0.6f, 0.0f}},
                 {"side", {6.5f, 1.6f, 1.5f}, {0.0f, 0.7f, 0.0f}},
                 {"top", {0.0f, 8.5f, 1.0f}, {0.0f, 0.0f, 0.0f}}},
                {},
                {{}, "chapter 01 is the first chapter: there is no chapter before it"}};
    }

    void declare(water::Params& params) override {
        params.addColor("light.color", &light_.color, {1.0f, 1.0f, 1.0f},
                        "colour of the point light");
        params.addFloat("light.intensity", &light_.intensity, 1.0f, 0.0f, 3.0f,
                        "I_light: scales the light colour");
        params.addColor("light.ambient", &light_.ambient, {0.45f, 0.45f, 0.5f},
                        "I_global: the global ambient light");
        params
            .addFloat("light.height", &light_.height, 2.6f, 0.3f, 6.0f,
                      "height of the light above the ground")
            .uniform = false;
        params
            .addFloat("light.radius", &light_.radius, 3.0f, 0.0f, 8.0f,
                      "distance of the light from the centre")
            .uniform = false;
        params
            .addFloat("light.angle", &light_.angle, 60.0f, 0.0f, 360.0f,
                      "where the light stands on its circle at time 0 (degrees)")
            .uniform = false;
        params
            .addFloat("light.speed", &light_.speed, 30.0f, -180.0f, 180.0f,
                      "how fast the light circles the scene (degrees per second)")
            .uniform = false;
        params.addChoice("shading.terms", &shading_.terms,
                         {"all", "ambient", "diffuse", "specular"}, 0,
                         "which ADS terms are summed: all, or one alone");
        params.addChoice("shading.model", &shading_.model, {"phong", "blinn-phong"}, 0,
                         "specular: Phong max(R.V,0)^a or Blinn-Phong max(N.H,0)^a");
        params.addFloat("shading.blinnScale", &shading_.blinnScale, 4.0f, 1.0f, 8.0f,
                        "Blinn-Phong exponent = shininess x this (about 4 matches Phong)");
        params
            .addChoice("material.sphere", &materials_[0], materialNames(), materialIndex("gold"),
                       "material preset of the sphere")
            .uniform = false;
        params
            .addChoice("material.torus", &materials_[1], materialNames(), materialIndex("jade"),
                       "material preset of the torus")
            .uniform = false;
        params
            .addChoice("material.cube", &materials_[2], materialNames(), materialIndex("ruby"),
                       "material preset of the cube")
            .uniform = false;
        params_ = &params;
    }

    void setup(water::SetupContext& context) override {
        lit_ = &context.shaders.load("object.vert", "object.frag");
        marker_ = &context.shaders.load("object.vert", "marker.frag");
        sphere_.emplace(water::makeUvSphere(0.75f, 48, 24));
        torus_.emplace(water::makeTorus(0.6f, 0.24f, 64, 24));
        cube_.emplace(water::makeCube(1.1f));
        ground_.emplace(water::makeGrid(14.0f, 14.0f, 1, 1));
        lightMarker_.emplace(water::makeUvSphere(0.08f, 16, 8));
    }

    void update(const water::Frame& frame) override {
        // The light circles the scene so the highlights visibly move over the objects.
        const float angle =
            glm::radians(light_.angle + light_.speed * static_cast<float>(frame.time));
        lightPosition_ = {light_.radius * std::cos(angle), light_.height,
                          light_.radius * std::sin(angle)};
    }

    void render(const water::Frame& frame, water::GpuTimer& timer) override {
        auto pass = timer.pass("scene");
        glEnable(GL_DEPTH_TEST);
        glEnable(GL_CULL_FACE);
        glClearColor(0.06f, 0.07f, 0.09f, 1.0f);
        // Depth and stencil share each pixel's 32-bit word (GL_DEPTH24_STENCIL8): clearing
        // both lets the driver simply fill the buffer, where a clear of the depth alone must
        // read every word to keep its stencil bits. Nothing here uses the stencil.
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);

        lit_->use();
        lit_->setParams(*params_);
        lit_->set("view", frame.view);
        lit_->set("projection", frame.projection);
        lit_->set("light.position", lightPosition_);
        lit_->set("cameraPosition", frame.camera->position());

        const glm::mat4 identity(1.0f);
        drawLit(*sphere_, glm::translate(identity, {-2.2f, 0.75f, 0.0f}), preset(0));
        drawLit(*torus_,
                glm::rotate(glm::translate(identity, {0.0f, 0.85f, -0.3f}), glm::radians(60.0f),
                            {1.0f, 0.0f, 0.0f}),
                preset(1));
        drawLit(*cube_,
                glm::rotate(glm::translate(identity, {2.2f, 0.55f, 0.2f}), glm::radians(30.0f),
                            {0.0f, 1.0f, 0.0f}),
                preset(2));
        // The ground: a plain, slightly glossy grey, so the diffuse fall-off is easy to see.
        const water::Material ground{
            "ground", {0.2f, 0.2f, 0.22f}, {0.32f, 0.32f, 0.34f}, {0.2f, 0.2f, 0.2f}, 16.0f};
        drawLit(*ground_, identity, ground);

        marker_->use();
        marker_->setParams(*params_);
        marker_->set("view", frame.view);
        marker_->set("projection", frame.projection);
        water::setModel(*marker_, glm::translate(identity, lightPosition_));
        lightMarker_->draw();
    }

  private:
    const water::Material& preset(int object) const {
        return water::materialPresets().at(
            static_cast<std::size_t>(materials_[static_cast<std::size_t>(object)]));
    }

    void drawLit(const water::Mesh& mesh, const glm::mat4& model, const water::Material& material) {
        water::setModel(*lit_, model);  // model and normalMatrix(model), the inverse transpose
        water::setMaterial(*lit_, material);
        mesh.draw();
    }

    // Values come from declare(); the members only hold them.
    struct Light {
        glm::vec3 color{0.0f};
        float intensity = 0.0f;
        glm::vec3 ambient{0.0f};
        float height = 0.0f;
        float radius = 0.0f;
        float angle = 0.0f;
        float speed = 0.0f;
    } light_;
    struct Shading {
        int terms = 0;
        int model = 0;
        float blinnScale = 0.0f;
    } shading_;
    int materials_[3] = {0, 0, 0};
    glm::vec3 lightPosition_{0.0f};

    const water::Params* params_ = nullptr;
    const water::Program* lit_ = nullptr;
    const water::Program* marker_ = nullptr;
    std::optional<water::Mesh> sphere_, torus_, cube_, ground_, lightMarker_;
};

}  // namespace

int main(int argc, char** argv) {
    return water::run<AdsLighting>(argc, argv);
}
