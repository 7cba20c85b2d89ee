#include "chapters/01_ads_lighting/lit_objects.hpp"

#include "chapters/01_ads_lighting/object_uniforms.hpp"
#include "common/core/color_space.hpp"

#include <glm/gtc/matrix_transform.hpp>
#include <glm/trigonometric.hpp>

#include <cmath>
#include <string>
#include <vector>

namespace water {
namespace {

std::vector<std::string> materialNames() {
    std::vector<std::string> names;
    for (const Material& m : materialPresets()) {
        names.emplace_back(m.name);
    }
    return names;
}

int materialIndex(const char* name) {
    const auto& presets = materialPresets();
    for (std::size_t i = 0; i < presets.size(); ++i) {
        if (presets[i].name == name) {
            return static_cast<int>(i);
        }
    }
    return 0;
}

}  // namespace

std::vector<CameraView> LitObjects::views() {
    return {{"front", {0.0f, 2.4f, 6.8f}, {0.0f, 0.6f, 0.0f}},
            {"side", {6.5f, 1.6f, 1.5f}, {0.0f, 0.7f, 0.0f}},
            {"top", {0.0f, 8.5f, 1.0f}, {0.0f, 0.0f, 0.0f}}};
}

void LitObjects::declare(Params& params) {
    params.addColor("light.color", &light_.color, {1.0f, 1.0f, 1.0f}, "colour of the point light");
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
    params.addChoice("shading.terms", &shading_.terms, {"all", "ambient", "diffuse", "specular"},
                     ShadingTerms::All, "which ADS terms are summed: all, or one alone");
    params.addChoice("shading.model", &shading_.model, {"phong", "blinn-phong"},
                     SpecularModel::Phong,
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

void LitObjects::setup(SetupContext& context) {
    lit_ = &context.shaders.load("01_ads_lighting/object.vert", "01_ads_lighting/object.frag");
    marker_ = &context.shaders.load("01_ads_lighting/object.vert", "01_ads_lighting/marker.frag");
    sphere_.emplace(makeUvSphere(0.75f, 48, 24));
    torus_.emplace(makeTorus(0.6f, 0.24f, 64, 24));
    cube_.emplace(makeCube(1.1f));
    ground_.emplace(makeGrid(14.0f, 14.0f, 1, 1));
    lightMarker_.emplace(makeUvSphere(0.08f, 16, 8));
}

void LitObjects::update(const Frame& frame) {
    // The light circles the scene so the highlights visibly move over the objects. One turn
    // takes 360 / |speed| seconds: the time within the turn, found in double precision, is
    // what any finite --time comes to.
    const double turn = light_.speed != 0.0f ? 360.0 / std::abs(light_.speed) : 1.0;
    const auto t = static_cast<float>(std::fmod(frame.time, turn));
    const float angle = glm::radians(light_.angle + light_.speed * t);
    lightPosition_ = {light_.radius * std::cos(angle), light_.height,
                      light_.radius * std::sin(angle)};
}

void LitObjects::render(const Frame& frame, GpuTimer& timer) {
    auto pass = timer.pass("scene");
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_CULL_FACE);
    // A display colour: cleared as the light that shows as it (the frame is encoded).
    const glm::vec3 background = linearFromSrgb(glm::vec3(0.06f, 0.07f, 0.09f));
    glClearColor(background.r, background.g, background.b, 1.0f);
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
    const Material ground{
        "ground", {0.2f, 0.2f, 0.22f}, {0.32f, 0.32f, 0.34f}, {0.2f, 0.2f, 0.2f}, 16.0f};
    drawLit(*ground_, identity, ground);

    marker_->use();
    marker_->setParams(*params_);
    marker_->set("view", frame.view);
    marker_->set("projection", frame.projection);
    setModel(*marker_, glm::translate(identity, lightPosition_));
    lightMarker_->draw();
}

const Material& LitObjects::preset(int object) const {
    return materialPresets().at(
        static_cast<std::size_t>(materials_[static_cast<std::size_t>(object)]));
}

void LitObjects::drawLit(const Mesh& mesh, const glm::mat4& model, const Material& material) {
    setModel(*lit_, model);  // model and normalMatrix(model), the inverse transpose
    setMaterial(*lit_, material);
    mesh.draw();
}

}  // namespace water
