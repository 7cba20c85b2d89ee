// The scene of the water chapters (02-08): a procedural sky cube map, a tiled pool below a
// water plane, a deck around it, and objects above, below and crossing the surface.
// It owns the geometry and the textures; each chapter owns the shaders that draw them, so
// the chapters differ only in what they teach.
#pragma once

#include "chapters/01_ads_lighting/lighting.hpp"
#include "chapters/02_reflection_refraction/water_math.hpp"
#include "common/core/camera.hpp"
#include "common/gl/gl_objects.hpp"
#include "common/gl/mesh.hpp"
#include "common/gl/shader.hpp"

#include <glm/mat4x4.hpp>

#include <array>
#include <optional>
#include <vector>

namespace water {

// Where things are, in metres. The water plane is y = waterHeight (a chapter parameter);
// the pool floor, walls and deck are fixed.
struct PoolLayout {
    float halfWidth = 4.0f;  // the pool spans x, z in [-halfWidth, halfWidth]
    float floorY = -2.0f;    // pool floor
    float deckY = 0.4f;      // top of the walls and the deck around the pool
    float deckHalfWidth = 40.0f;
};

// The sun: a directional light, also drawn in the sky.
glm::vec3 poolSunDirection();  // unit, towards the sun

// The camera presets every water chapter has: `above` (the default) and `below` the surface.
std::vector<CameraView> poolViews();
// How one pass sees the world: the camera's matrices and position, and the clip plane that
// keeps one side of the water (w = 1 with a zero normal keeps everything).
struct WorldView {
    glm::mat4 view;
    glm::mat4 projection;
    glm::vec3 eye;
    glm::vec4 clipPlane{0.0f, 0.0f, 0.0f, 1.0f};
    std::optional<PixelRect> scissor;  // draw only these pixels (the rest is cleared)
};

// The sky cube map's six faces as the pool scene uses them (the pool's sun, 256 x 256 texels
// each): pure CPU work, about 25 ms, which needs no GL context and so can be made on another
// thread while the window opens (WaterWorld::declare does).
std::array<Image, 6> makePoolSkyFaces();

class PoolScene {
  public:
    PoolScene();
    explicit PoolScene(const std::array<Image, 6>& skyFaces);  // faces from makePoolSkyFaces

    // Clears the bound framebuffer and draws every solid: the matte ones (the deck: no visible
    // highlight) with `matte`, a variant of the program compiled without the specular term
    // (MATTE 1), the others with `solids`. Sets the uniforms view, projection, cameraPosition,
    // clipPlane, sun.direction and tiles on both; the chapter sets its own parameters first.
    void drawSolids(const Program& solids, const Program& matte, const WorldView& world) const;
    // Every solid's depth only, as a light sees them (a shadow map: chapter 08), into the bound
    // target, which it does not clear: both faces, so that a wall lit from behind still casts its
    // shadow. Sets view, projection and the per-part model on `depth`.
    void drawDepth(const Program& depth, const WorldView& world) const;
    // The sky cube with `sky`, at the far plane (depth 1), so only where nothing nearer was
    // drawn: draw it last. Sets view, projection, cameraPosition, clipPlane, skyBox, deckY and
    // deckHalfWidth.
    void drawSky(const Program& sky, const WorldView& world) const;

    // The flat water surface: one quad over the pool's opening at y = 0 (the water's vertex
    // shader lifts it to water.height).
    void drawWaterSurface() const;

    const PoolLayout& layout() const { return layout_; }

    // Parts a chapter adds and moves (chapter 07's floating objects), drawn in every pass like
    // the pool's own. The shapes are the pool's meshes: a unit sphere (radius 1), a unit cube
    // (side 1) and the torus (radii 0.55 and 0.2), all centred on their origin.
    enum class Shape { Sphere, Cube, Torus };
    std::size_t addPart(Shape shape, const Material& material, const glm::mat4& model);
    void setPartModel(std::size_t part, const glm::mat4& model);
    void setPartVisible(std::size_t part, bool visible);

  private:
    // Every solid part: sets `model`, `normalMatrix`, `material.*`, `uvScale` and `textured`
    // per part and binds its texture to unit 1 (`tiles`).
    void drawParts(const Program& program, bool matte) const;

    struct Part {
        const Mesh* mesh;
        glm::mat4 model;
        Material material;
        const Texture* texture;  // nullptr: plain material colour
        glm::vec2 uvScale;
        bool visible = true;
        bool matte() const;  // a highlight too faint to see: drawn without the specular term
    };
    PoolLayout layout_;
    Texture sky_;
    Texture tiles_;
    Texture deckTiles_;
    std::optional<Mesh> skyCube_, quad_, deckSlab_, sphere_, torus_, cube_, waterSurface_;
    std::vector<Part> parts_;
};

}  // namespace water
