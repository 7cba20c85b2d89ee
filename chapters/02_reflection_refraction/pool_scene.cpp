#include "chapters/02_reflection_refraction/pool_scene.hpp"

#include "chapters/01_ads_lighting/object_uniforms.hpp"
#include "common/core/mesh_data.hpp"
#include "common/core/procedural.hpp"
#include "common/gl/clip_distance.hpp"

#include <glm/gtc/matrix_transform.hpp>

namespace water {
namespace {

// RGB8 texels padded to RGBA8: four-byte texels are the ones a GPU fetches natively. The tiles'
// colours are display colours: stored as sRGB, sampled as linear light.
Texture makeTileTexture2D(const Image& image) {
    Image rgba{image.width, image.height, 4, {}};
    rgba.pixels.reserve(image.pixels.size() / 3 * 4);
    for (std::size_t i = 0; i + 2 < image.pixels.size(); i += 3) {
        rgba.pixels.insert(rgba.pixels.end(),
                           {image.pixels[i], image.pixels[i + 1], image.pixels[i + 2], 255});
    }
    return makeMipmappedTexture(rgba, ColorSpace::Srgb);
}

// The sky's colours are display colours too: GL_SRGB8, decoded to linear light when sampled.
Texture makeSkyTexture(const std::array<Image, 6>& faces) {
    Texture texture(GL_TEXTURE_CUBE_MAP);
    glBindTexture(GL_TEXTURE_CUBE_MAP, texture.id());
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    for (int face = 0; face < 6; ++face) {
        const Image& image = faces[static_cast<std::size_t>(face)];
        glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + static_cast<GLenum>(face), 0, GL_SRGB8,
                     image.width, image.height, 0, GL_RGB, GL_UNSIGNED_BYTE, image.pixels.data());
    }
    texture.setSampling(GL_LINEAR, GL_CLAMP_TO_EDGE);
    return texture;
}

// A quad of the unit grid (1 x 1 in XZ, facing +Y) placed by `model`.
glm::mat4 placeQuad(glm::vec3 centre, glm::vec3 right, glm::vec3 normal, float width,
                    float height) {
    // The grid's x runs along `right`, its z along cross(right, normal), its y along normal.
    const glm::vec3 along = glm::cross(right, normal);
    glm::mat4 m(1.0f);
    m[0] = glm::vec4(right * width, 0.0f);
    m[1] = glm::vec4(normal, 0.0f);
    m[2] = glm::vec4(along * height, 0.0f);
    m[3] = glm::vec4(centre, 1.0f);
    return m;
}

// Draw only inside the pass's scissor rectangle, if it has one.
void setScissor(const WorldView& world) {
    if (world.scissor) {
        glEnable(GL_SCISSOR_TEST);
        glScissor(world.scissor->x, world.scissor->y, world.scissor->width, world.scissor->height);
    }
}

// The uniforms every pass shares: how the pass sees the world.
void setWorldView(const Program& program, const WorldView& world) {
    program.set("view", world.view);
    program.set("projection", world.projection);
    program.set("cameraPosition", world.eye);
    program.set("clipPlane", world.clipPlane);
}

}  // namespace

glm::vec3 poolSunDirection() {
    return glm::normalize(glm::vec3(-0.45f, 0.55f, -0.7f));
}

std::vector<CameraView> poolViews() {
    return {{"above", {-0.8f, 3.4f, 7.2f}, {0.2f, -0.6f, -0.5f}},
            {"below", {-3.2f, -1.25f, 3.3f}, {1.2f, -0.75f, -1.6f}}};
}

std::array<Image, 6> makePoolSkyFaces() {
    return makeSkyCubeMap(256, poolSunDirection());
}

PoolScene::PoolScene() : PoolScene(makePoolSkyFaces()) {}

PoolScene::PoolScene(const std::array<Image, 6>& skyFaces) : sky_(makeSkyTexture(skyFaces)) {
    // Pale blue tiles 25 cm across with dark grout 3 cm wide: dark in every channel, not only
    // in the red the water takes first, and wide enough to show in the refraction texture at
    // 0.4 of the window, so the floor's grid reads through the water.
    const Image tiles =
        makeTileTexture(256, 4, {0.62f, 0.84f, 0.92f}, {0.13f, 0.18f, 0.24f}, 0.12f);
    tiles_ = makeTileTexture2D(tiles);
    const Image stone =
        makeTileTexture(256, 2, {0.78f, 0.72f, 0.62f}, {0.45f, 0.42f, 0.38f}, 0.03f);
    deckTiles_ = makeTileTexture2D(stone);

    skyCube_.emplace(makeCube(2.0f));
    quad_.emplace(makeGrid(1.0f, 1.0f, 1, 1));
    sphere_.emplace(makeUvSphere(1.0f, 32, 16));
    torus_.emplace(makeTorus(0.55f, 0.2f, 40, 16));
    cube_.emplace(makeCube(1.0f));
    const float w = layout_.halfWidth;
    // A flat surface needs no more than one quad (two triangles). Chapters that displace it
    // make their own grid.
    waterSurface_.emplace(makeGrid(2.0f * w, 2.0f * w, 1, 1));

    const Material tile{"tile", glm::vec3(0.55f), glm::vec3(0.85f), glm::vec3(0.25f), 40.0f};
    const Material deck{"deck", glm::vec3(0.5f), glm::vec3(0.8f), glm::vec3(0.05f), 8.0f};
    const float depth = layout_.deckY - layout_.floorY;
    const float tilesPerMetre = 1.0f;  // one texture repeat (4 tiles) per metre
    const glm::vec3 x(1, 0, 0), y(0, 1, 0), z(0, 0, 1);

    // Pool floor and the four walls, all facing into the pool.
    parts_.push_back({&*quad_, placeQuad({0, layout_.floorY, 0}, x, y, 2 * w, 2 * w), tile, &tiles_,
                      glm::vec2(2 * w * tilesPerMetre)});
    const float wallY = layout_.floorY + depth * 0.5f;
    const glm::vec2 wallUv(2 * w * tilesPerMetre, depth * tilesPerMetre);
    parts_.push_back(
        {&*quad_, placeQuad({0, wallY, -w}, x, z, 2 * w, depth), tile, &tiles_, wallUv});
    parts_.push_back(
        {&*quad_, placeQuad({0, wallY, w}, -x, -z, 2 * w, depth), tile, &tiles_, wallUv});
    parts_.push_back(
        {&*quad_, placeQuad({-w, wallY, 0}, -z, x, 2 * w, depth), tile, &tiles_, wallUv});
    parts_.push_back(
        {&*quad_, placeQuad({w, wallY, 0}, z, -x, 2 * w, depth), tile, &tiles_, wallUv});

    // The deck: four slabs around the pool's opening, out to the horizon. The two long ones
    // are cut where the short ones and the walls meet their inner edge (x = -w and w): with a
    // vertex there the edges share their ends, and no pixel of the clear colour shows between
    // them (a crack that the sky, cut off below the deck's horizon, no longer covers).
    const float d = layout_.deckHalfWidth;
    const float side = (d - w);
    const glm::vec2 deckUv(0.5f);
    deckSlab_.emplace(makeGridAt(1.0f, 1.0f, {(d - w) / (2 * d), (d + w) / (2 * d)}));
    parts_.push_back({&*deckSlab_,
                      placeQuad({0, layout_.deckY, -(w + side * 0.5f)}, x, y, 2 * d, side), deck,
                      &deckTiles_, glm::vec2(2 * d, side) * deckUv});
    parts_.push_back({&*deckSlab_,
                      placeQuad({0, layout_.deckY, w + side * 0.5f}, x, y, 2 * d, side), deck,
                      &deckTiles_, glm::vec2(2 * d, side) * deckUv});
    parts_.push_back({&*quad_, placeQuad({-(w + side * 0.5f), layout_.deckY, 0}, x, y, side, 2 * w),
                      deck, &deckTiles_, glm::vec2(side, 2 * w) * deckUv});
    parts_.push_back({&*quad_, placeQuad({w + side * 0.5f, layout_.deckY, 0}, x, y, side, 2 * w),
                      deck, &deckTiles_, glm::vec2(side, 2 * w) * deckUv});

    // Objects: above the water, below it, and crossing the surface.
    const glm::mat4 identity(1.0f);
    // The gold sphere rests on the deck by the pool's edge, where the water reflects it.
    parts_.push_back(
        {&*sphere_,
         glm::scale(glm::translate(identity, {4.7f, layout_.deckY + 0.6f, -1.4f}), glm::vec3(0.6f)),
         materialPreset("gold"), nullptr, glm::vec2(1.0f)});
    parts_.push_back({&*torus_,
                      glm::rotate(glm::translate(identity, {-1.6f, layout_.floorY + 0.6f, 0.8f}),
                                  glm::radians(70.0f), {1, 0, 0.3f}),
                      materialPreset("jade"), nullptr, glm::vec2(1.0f)});
    parts_.push_back({&*cube_,
                      glm::scale(glm::rotate(glm::translate(identity, {-1.4f, -0.6f, -1.8f}),
                                             glm::radians(25.0f), {0, 1, 0}),
                                 {0.7f, 2.6f, 0.7f}),
                      materialPreset("ruby"), nullptr, glm::vec2(1.0f)});
    parts_.push_back({&*sphere_,
                      glm::scale(glm::translate(identity, {1.2f, 0.0f, 1.4f}), glm::vec3(0.55f)),
                      materialPreset("pearl"), nullptr, glm::vec2(1.0f)});
}

bool PoolScene::Part::matte() const {
    // The deck's 0.05 with an exponent of 8 adds at most 13 of 255 levels, spread thin.
    return glm::all(glm::lessThanEqual(material.specular, glm::vec3(0.05f)));
}

void PoolScene::drawSolids(const Program& solids, const Program& matte,
                           const WorldView& world) const {
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    // The stencil too, though nothing uses it: depth and stencil share each 32-bit word, and
    // a clear of the depth alone must keep the stencil's bits of every pixel, which a driver
    // may do by reading, masking and writing the whole buffer (chapter 01's page).
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_CULL_FACE);
    setScissor(world);
    for (const Program* program : {&matte, &solids}) {
        program->use();
        setWorldView(*program, world);
        program->set("sun.direction", poolSunDirection());
        program->set("tiles", 1);
        drawParts(*program, program == &matte);
    }
    glDisable(GL_SCISSOR_TEST);
}

void PoolScene::drawDepth(const Program& depth, const WorldView& world) const {
    glEnable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    depth.use();
    setWorldView(depth, world);
    for (const bool matte : {true, false}) {
        drawParts(depth, matte);
    }
    glEnable(GL_CULL_FACE);
}

void PoolScene::drawSky(const Program& sky, const WorldView& world) const {
    setScissor(world);
    glDepthFunc(GL_LEQUAL);  // the sky lies exactly at the far plane
    glDisable(GL_CULL_FACE);
    sky.use();
    setWorldView(sky, world);
    sky.set("skyBox", 0);
    // Where the deck hides the sky, the sky box is cut off
    // (shaders/02_reflection_refraction/sky.vert), also in a pass that does not clip otherwise.
    sky.set("deckY", layout_.deckY);
    sky.set("deckHalfWidth", layout_.deckHalfWidth);
    const bool clipping = clipDistance0On();
    setClipDistance0(true);
    sky_.bind(0);
    skyCube_->draw();
    if (!clipping) {
        setClipDistance0(false);
    }
    glEnable(GL_CULL_FACE);
    glDepthFunc(GL_LESS);
    glDisable(GL_SCISSOR_TEST);
}

void PoolScene::drawParts(const Program& program, bool matte) const {
    for (const Part& part : parts_) {
        if (!part.visible || part.matte() != matte) {
            continue;
        }
        if (part.texture != nullptr) {
            part.texture->bind(1);
        }
        setModel(program, part.model);
        setMaterial(program, part.material);
        program.set("textured", part.texture != nullptr);
        program.set("uvScale", part.uvScale);
        part.mesh->draw();
    }
}

std::size_t PoolScene::addPart(Shape shape, const Material& material, const glm::mat4& model) {
    const Mesh* mesh = shape == Shape::Sphere ? &*sphere_
                       : shape == Shape::Cube ? &*cube_
                                              : &*torus_;
    parts_.push_back({mesh, model, material, nullptr, glm::vec2(1.0f), true});
    return parts_.size() - 1;
}

void PoolScene::setPartModel(std::size_t part, const glm::mat4& model) {
    parts_.at(part).model = model;
}

void PoolScene::setPartVisible(std::size_t part, bool visible) {
    parts_.at(part).visible = visible;
}

void PoolScene::drawWaterSurface() const {
    waterSurface_->draw();
}

}  // namespace water
