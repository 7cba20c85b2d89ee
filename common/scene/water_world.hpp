// Chapter 02's lesson, frozen: the pool world seen through a flat water plane, with its
// reflection and refraction passes above and below the surface and the debug insets.
// Chapter 02 writes all of this out in its main.cpp; chapters 03-08 call it from here, so that
// their main.cpp holds only what they teach. The golden test "03 with the noise off renders
// chapter 02" keeps the two copies the same.
//
// A frame of a water chapter:
//
//   world_.drawPasses(frame, timer);        // reflection, refraction, the camera's side
//   {
//       auto pass = timer.pass("water");
//       world_.useSurface(*surface_, frame);  // the chapter's water program, the textures
//       ...                                   // the chapter's own uniforms and textures
//       world_.drawSurface();
//   }
//   world_.drawSky(frame, timer);           // last: only where nothing nearer is
//   world_.drawInsets(frame, timer);
//
// Texture units 0 and 1 belong to the world (the sky and the tiles in the passes, the
// reflection and the refraction in the water pass); a chapter binds its own from unit 2 on.
#pragma once

#include "common/app/app.hpp"
#include "common/core/water_math.hpp"
#include "common/gl/gl_objects.hpp"
#include "common/scene/pool_scene.hpp"
#include "common/scene/texture_insets.hpp"

#include <algorithm>
#include <functional>
#include <future>
#include <optional>
#include <string>

namespace water {

// The GLSL of the world's passes, relative to the chapter's shader folder ("common/..." for the
// shared ones). A chapter that fills an extension point of the pool's shaders (see
// shaders/common/pool/scene_body.glsl and sky_body.glsl) names its own files here.
struct WorldShaders {
    std::string sceneVertex = "common/pool/scene.vert";
    std::string sceneFragment = "common/pool/scene.frag";
    std::string skyVertex = "common/pool/sky.vert";
    std::string skyFragment = "common/pool/sky.frag";
};

class WaterWorld {
  public:
    // The world's parameters: water.height, .reflectivity, .tint, .tintStrength;
    // passes.clipOffset, .reflectionScale, .refractionScale, .insets; sun.color, .ambient.
    // `insetsByDefault`: chapter 02 shows its two textures from the start, later chapters on
    // demand.
    void declare(Params& params, bool insetsByDefault = false);
    // Loads the programs and makes the pool and the two framebuffers.
    void setup(ShaderLibrary& shaders, const WorldShaders& files = {});

    // How far the drawn surface reaches above and below the plane (a chapter whose water is
    // displaced by waves sets it each frame): each pass then keeps at least that much beyond
    // the plane (the clip offset grows to it) and draws all that the surface may cover.
    void setSurfaceReach(float metres) { surfaceReach_ = metres; }
    // How far a water shader may move its lookups, as a share of the frame's width (chapter 06's
    // distortion): the passes' rectangles grow by that much, so a moved lookup finds what the
    // pass drew there rather than its clear colour.
    void setLookupReach(float share) { lookupReach_ = share; }

    // The reflection and the refraction pass into their textures, then the solids on the
    // camera's side of the plane into the frame's target, which stays bound.
    void drawPasses(const Frame& frame, GpuTimer& timer);
    // The sky in the frame's target, after the water: it lies at the far plane, so it is drawn
    // only where neither a solid nor the water is (not at all from under water, unless the
    // camera is within the clip offset of the plane).
    void drawSky(const Frame& frame, GpuTimer& timer) const;

    // Uses `surface` (a chapter's water program) and sets what every water shader reads: the
    // parameters, view, projection, cameraBelow, cameraPosition, sun.direction, poolWidth, and
    // the reflection and refraction textures on units 0 and 1 (reflectionTexture,
    // refractionTexture).
    void useSurface(const Program& surface, const Frame& frame) const;
    // The flat water: one quad over the pool's opening, seen from both sides.
    void drawSurface() const;

    // The reflection (left) and refraction (right) textures in the corner, when passes.insets
    // is on; `y` is their bottom edge in pixels.
    void drawInsets(const Frame& frame, GpuTimer& timer, int y = 8) const;

    // The solids' and the sky's shaders come in variants: each pass compiles only the light of
    // its side of the surface (WATER_SIDE 1 for a pass that looks at what lies under the water,
    // 0 for one that looks at the air), and a chapter may add defines of its own for the code
    // its settings need (a driver such as Mesa's llvmpipe runs both sides of a branch on a
    // uniform, so code that a setting switches off still costs its time unless it is not
    // compiled in). Call before drawPasses() when they change; the variants are made on demand.
    void setShaderDefines(const std::string& defines) { defines_ = defines; }
    // Uniforms of a chapter's own (an extension point's textures, say) for the solids' program
    // of every pass, called with that program in use right before it draws.
    void setSceneUniforms(std::function<void(const Program&)> set) {
        sceneUniforms_ = std::move(set);
    }

    bool cameraBelow(const Frame& frame) const;
    // Within the clip offset of the plane (diving through it): the camera may see both sides
    // past the waves, so the main pass draws both and the sky is drawn from below too.
    bool cameraAtSurface(const Frame& frame) const;
    float waterHeight() const { return water_.height; }
    float reflectivity() const { return water_.reflectivity; }
    // passes.clipOffset, or the surface's reach where that is larger.
    float clipOffset() const { return std::max(clipOffset_, surfaceReach_); }
    const PoolScene& pool() const { return *pool_; }
    PoolScene& pool() { return *pool_; }
    const Framebuffer& reflection() const { return *reflection_; }
    const Framebuffer& refraction() const { return *refraction_; }

  private:
    // Every solid, as one pass sees them (the sky comes after, where the pass needs it). `pass`
    // is 0 for the reflection, 1 the refraction, 2 the camera's view; `below` the real camera.
    void drawSolids(const WorldView& world, int pass, bool below) const;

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
    float surfaceReach_ = 0.0f;
    float lookupReach_ = 0.0f;
    bool showInsets_ = false;
    glm::vec3 sunColor_{0.0f};
    glm::vec3 sunAmbient_{0.0f};

    // The solids' and the sky's programs of one side of the surface.
    // `matte`: the variant without the specular term, for the parts whose highlight is too
    // faint to see (PoolScene::drawSolids).
    const Program& sceneProgram(bool waterSide, bool matte) const;
    const Program& skyProgram() const;

    const Params* params_ = nullptr;
    ShaderLibrary* shaders_ = nullptr;
    WorldShaders files_;
    std::string defines_;
    std::function<void(const Program&)> sceneUniforms_;
    std::future<std::array<Image, 6>> skyFaces_;  // started by declare(), used by setup()
    std::optional<PoolScene> pool_;
    std::optional<TextureInsets> insets_;
    std::optional<Framebuffer> reflection_, refraction_;
};

}  // namespace water
