// Chapter 01's lesson: objects on a ground plane, lit per fragment by one point light with the
// ADS model,
//   I = I_global*k_a + I_light*k_d*max(N.L, 0) + I_light*k_s*max(R.V, 0)^alpha,
// each with a material from the classic published table; each term can be shown alone, and
// Phong (R.V) set beside Blinn-Phong (N.H). The terms themselves are lighting.hpp and their GLSL
// twin shaders/01_ads_lighting/lighting.glsl, which every later chapter lights its scene with.
#pragma once

#include "chapters/01_ads_lighting/lighting.hpp"
#include "common/app/app.hpp"
#include "common/gl/mesh.hpp"

#include <glm/vec3.hpp>

#include <optional>
#include <vector>

namespace water {

// Which ADS terms are summed (shading.terms), and the specular model (shading.model).
enum class ShadingTerms { All, Ambient, Diffuse, Specular };
enum class SpecularModel { Phong, BlinnPhong };

class LitObjects : public Chapter {
  public:
    // The camera presets: front (the default), side and top.
    static std::vector<CameraView> views();

    // light.*, shading.*, material.sphere, .torus, .cube.
    void declare(Params& params) override;
    void setup(SetupContext& context) override;
    // The light circles the scene, so the highlights visibly move over the objects.
    void update(const Frame& frame) override;
    void render(const Frame& frame, GpuTimer& timer) override;

  private:
    const Material& preset(int object) const;
    void drawLit(const Mesh& mesh, const glm::mat4& model, const Material& material);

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
        ShadingTerms terms = ShadingTerms::All;
        SpecularModel model = SpecularModel::Phong;
        float blinnScale = 0.0f;
    } shading_;
    int materials_[3] = {0, 0, 0};  // indices into materialPresets()
    glm::vec3 lightPosition_{0.0f};

    const Params* params_ = nullptr;
    const Program* lit_ = nullptr;
    const Program* marker_ = nullptr;
    std::optional<Mesh> sphere_, torus_, cube_, ground_, lightMarker_;
};

}  // namespace water
