// Chapter 08's lesson on the GPU, the course paper's sections 7 and 8: caustics on what lies under
// chapter 07's water, in two models (caustics.model),
//   bands:   lightBand = (1 - |sin(2 pi noise(w p))|)^sharpness, w = 8, sharpness 4, looked up
//            where the refracted sun ray through the point meets the moving surface;
//   photons: a grid over the surface sends its light along the refracted rays to the floor;
//            each cell gathers (its area) / (the area it lands on) into a floor texture,
// side by side with caustics.compare; and the complete scene, with a dive through the surface.
#pragma once

#include "chapters/07_animated_water/animated_water.hpp"
#include "chapters/08_caustics/caustics.hpp"
#include "chapters/08_caustics/shadow_map.hpp"
#include "chapters/08_caustics/sun_shadows.hpp"

#include <optional>
#include <vector>

namespace water {

// The scene's passes read the photons' texture and the two shadow maps from these units.
inline constexpr int kCausticsUnit = kHeightMapUnit + 1;
inline constexpr int kShadowAboveUnit = kCausticsUnit + 1;
inline constexpr int kShadowBelowUnit = kShadowAboveUnit + 1;

enum class CausticsModel { Bands, Photons };

class CausticWater : public AnimatedWater {
  public:
    // Chapter 07's views, and "dive" (after above and below): down through the surface and
    // back, a 12 s loop (the same at any --time): above at t = 0, exactly at the water at
    // t = 3, below at 6, at the water again at 9.
    static std::vector<CameraView> views();
    // The photons' texture: one float channel (scene.frag reads .r). Half floats: the photons
    // add up in it, and a browser blends into 32-bit floats only with EXT_float_blend.
    static constexpr GLenum kPhotonFormat = GL_R16F;

    // Chapter 07's, then caustics.*.
    void declare(Params& params) override;
    void setup(SetupContext& context) override;
    void update(const Frame& frame) override;
    // The frame with the model chosen, or with caustics.compare the same frame twice: the bands
    // on the left, the photons on the right.
    void render(const Frame& frame, GpuTimer& timer) override;
    // The comparison's labels, and the bands' plot (caustics.plot).
    void overlay(const Frame& frame) override;

  protected:
    // Chapter 07's, then the sun's shadow maps and the photon pass when the frame shows the
    // photons.
    void beforePasses(const Frame& frame, GpuTimer& timer) override;
    std::string sceneFragment() const override { return "08_caustics/scene.frag"; }
    // The model is compiled in: CAUSTICS_PHOTONS; and the shadows, SUN_SHADOWS.
    ShaderDefines shaderDefines() const override;
    // The photons' texture, the pool's net, the shadow maps.
    void setPassUniforms(const Program& solids) const override;

  private:
    // The photon pass: the grid's cells, landed on the floor and the lit walls, add up in the
    // texture of the pool's net.
    void drawPhotons();
    // The pool's net for the light under flat water (caustics.hpp), and as the uniform `net`.
    CausticNet net() const;
    void drawBandPlot(const Frame& frame) const;
    void setNet(const Program& program) const;
    // The sun's two shadow maps (sun_shadows.hpp): the solids seen from the sun, and those under
    // the water seen along its light there; and their uniforms on a program.
    void drawShadows();
    void setShadows(const Program& program) const;

    // Values come from declare(); the members only hold them.
    CausticsModel model_ = CausticsModel::Bands;
    int grid_ = 0, resolution_ = 0;
    float frequency_ = 0.0f, sharpness_ = 0.0f, intensity_ = 0.0f;
    glm::vec3 tint_{0.0f};
    bool shadows_ = false, compare_ = false, sunShadows_ = false, plot_ = false;

    CausticsModel drawn_ = CausticsModel::Bands;  // the model of the frame being drawn
    int gridBuilt_ = -1;
    const Program* photons_ = nullptr;
    const Program* depth_ = nullptr;
    std::optional<ShadowMap> shadowAbove_, shadowBelow_;
    glm::mat4 shadowAboveMatrix_{1.0f}, shadowBelowMatrix_{1.0f};
    std::optional<Mesh> photonGrid_;
    std::optional<Framebuffer> causticsTarget_, compareTarget_;
};

}  // namespace water
