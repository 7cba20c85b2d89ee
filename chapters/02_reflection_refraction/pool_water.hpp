// Chapter 02's lesson: the pool seen through a flat water plane. Two offscreen passes render
// the world into textures - the reflection (the world mirrored in the plane, clipped to the
// camera's side) and the refraction (the world beyond the plane) - and the water samples both
// where it lies on the screen. Under water the two swap roles: the underside reflects the pool,
// and the sky is seen through the surface.
//
// Chapters 03-08 build on this class: each derives from the one before it and fills the
// extension points below. A frame, in the order render() calls them:
//
//   beforePasses(frame, timer)          work the passes read (chapter 06: the height map)
//   the reflection, the refraction and the camera's side of the world (drawPasses): the solids'
//       and the sky's programs from sceneFragment() / skyFragment() with shaderDefines(), and
//       setPassUniforms() on each solids' program
//   the water pass: waterProgram(frame), setWaterUniforms(), drawWaterSurface()
//   the sky (last: only where nothing nearer is), the insets at insetsY(), afterWater()
#pragma once

#include "chapters/02_reflection_refraction/pool_scene.hpp"
#include "chapters/02_reflection_refraction/water_math.hpp"
#include "common/app/app.hpp"
#include "common/core/shader_defines.hpp"
#include "common/gl/gl_objects.hpp"
#include "common/gl/texture_insets.hpp"

#include <algorithm>
#include <array>
#include <future>
#include <optional>
#include <string>
#include <vector>

namespace water {

// The texture units of the water pass, each named once: the reflection and the refraction. (In
// the solids' passes PoolScene binds the sky and the tiles to the same two.) A later chapter
// binds its own from kFirstChapterTextureUnit on.
inline constexpr int kReflectionUnit = 0;
inline constexpr int kRefractionUnit = 1;
inline constexpr int kFirstChapterTextureUnit = 2;

class PoolWater : public Chapter {
  public:
    // The pool's views: above (the default) and below the surface.
    static std::vector<CameraView> views() { return poolViews(); }

    // water.height, .reflectivity, .tint, .tintStrength; passes.clipOffset, .reflectionScale,
    // .refractionScale, .insets; sun.color, .ambient.
    void declare(Params& params) override;
    // The pool, the two framebuffers, the insets (the programs are made when first drawn).
    void setup(SetupContext& context) override;
    void render(const Frame& frame, GpuTimer& timer) override;

  protected:
    // Which side of a pass's world a program draws: the air, or what lies under the water.
    enum class Side { Air, Water };
    // The three passes of a frame.
    enum class Pass { Reflection, Refraction, Camera };

    // --- extension points (each does nothing new here) ---
    virtual void beforePasses(const Frame& frame, GpuTimer& timer);
    // The solids' and the sky's fragment shaders (relative to the shader folder).
    virtual std::string sceneFragment() const { return "02_reflection_refraction/scene.frag"; }
    virtual std::string skyFragment() const { return "02_reflection_refraction/sky.frag"; }
    // What the settings compile into every program (the solids', the sky's, the water's).
    virtual ShaderDefines shaderDefines() const { return {}; }
    // Uniforms of a later chapter's own for the solids' programs, set right before they draw.
    virtual void setPassUniforms(const Program& solids) const;
    // The water's program, for the camera's side (the variant its settings need).
    virtual const Program& waterProgram(const Frame& frame);
    // Uniforms and textures of a later chapter's own for the water program (in use).
    virtual void setWaterUniforms(const Program& water, const Frame& frame) const;
    // The water: one quad over the pool's opening, seen from both sides.
    virtual void drawWaterSurface(const Program& water) const;
    // How far the drawn surface reaches above and below the plane (chapter 04's displaced
    // grid): each pass keeps at least that much beyond the plane and draws all it may cover.
    virtual float surfaceReach() const { return 0.0f; }
    // How far the water shader may move its lookups, as a share of the frame's width (chapter
    // 06's distortion): the passes draw that much more around the water.
    virtual float lookupReach() const { return 0.0f; }
    // The bottom edge of the insets, in pixels.
    virtual int insetsY(const Frame& frame) const;
    // What a chapter draws over the frame after the water and the sky (panels).
    virtual void afterWater(const Frame& frame, GpuTimer& timer);

    // --- what the chapters after this one read ---
    bool cameraBelow(const Frame& frame) const;
    // Within the clip offset of the plane (diving through it): the camera may see both sides
    // past the waves, so the main pass draws both and the sky is drawn from below too.
    bool cameraAtSurface(const Frame& frame) const;
    float waterHeight() const { return water_.height; }
    float reflectivity() const { return water_.reflectivity; }
    float poolWidth() const { return 2.0f * pool_->layout().halfWidth; }
    // passes.clipOffset, or the surface's reach where that is larger.
    float clipOffset() const { return std::max(clipOffset_, surfaceReach()); }
    const PoolScene& pool() const { return *pool_; }
    PoolScene& pool() { return *pool_; }
    const Framebuffer& refraction() const { return *refraction_; }
    ShaderLibrary& shaders() const { return *shaders_; }
    const Params& params() const { return *params_; }

  private:
    // The reflection and the refraction into their textures, then the solids on the camera's
    // side into the frame's target, which stays bound.
    void drawPasses(const Frame& frame, GpuTimer& timer);
    void drawWater(const Frame& frame, GpuTimer& timer);
    // The sky in the frame's target, after the water: it lies at the far plane, so it is drawn
    // only where neither a solid nor the water is (not at all from under water, unless the
    // camera is within the clip offset of the plane).
    void drawSky(const Frame& frame, GpuTimer& timer);
    // The reflection (left) and refraction (right) textures in the corner (passes.insets).
    void drawInsets(const Frame& frame, GpuTimer& timer) const;
    // Every solid, as one pass sees them (the sky comes after, where the pass needs it).
    void drawSolids(const WorldView& world, Pass pass, bool below);
    // The mip bias of the tiles in a pass (the uniform tileDetail): half log2 of its scale.
    float tileDetail(Pass pass) const;
    // The pixels of `target` where the water (with its reach) lies on screen.
    PixelRect waterRect(const Frame& frame, const Framebuffer& target) const;

    // The solids' program of one side of the surface, and its variant without the specular
    // term for the parts whose highlight is too faint to see (PoolScene::drawSolids); the sky's.
    // bothSides: the pass draws both sides of the surface (a camera diving through it).
    const Program& solidsProgram(Side side, bool matte, bool bothSides = false) const;
    const Program& skyProgram() const;

    // Values come from declare(); the members only hold them.
    struct Water {
        float height = 0.0f;
        float reflectivity = 0.0f;
        glm::vec3 tint{0.0f};
        float tintStrength = 0.0f;
    } water_;
    float clipOffset_ = 0.0f;
    float reflectionScale_ = 1.0f;
    float refractionScale_ = 1.0f;
    bool showInsets_ = false;
    glm::vec3 sunColor_{0.0f};
    glm::vec3 sunAmbient_{0.0f};

    const Params* params_ = nullptr;
    ShaderLibrary* shaders_ = nullptr;
    std::future<std::array<Image, 6>> skyFaces_;  // started by declare(), used by setup()
    std::optional<PoolScene> pool_;
    std::optional<TextureInsets> insets_;
    std::optional<Framebuffer> reflection_, refraction_;
};

}  // namespace water
