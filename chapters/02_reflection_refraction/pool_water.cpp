#include "chapters/02_reflection_refraction/pool_water.hpp"

#include "common/core/background.hpp"
#include "common/gl/clip_distance.hpp"

#include <cmath>

namespace water {
namespace {

// A clip plane that keeps every point: 0x + 0y + 0z + 1 > 0.
const glm::vec4 kKeepEverything(0.0f, 0.0f, 0.0f, 1.0f);

}  // namespace

void PoolWater::declare(Params& params) {
    params.addFloat("water.height", &water_.height, 0.0f, -1.5f, 0.35f,
                    "height h of the water plane (metres)");
    params.addFloat("water.reflectivity", &water_.reflectivity, 0.5f, 0.0f, 1.0f,
                    "share of the reflection in the mix with the refraction");
    params.addColor("water.tint", &water_.tint, {0.05f, 0.3f, 0.35f}, "colour of the water");
    params.addFloat("water.tintStrength", &water_.tintStrength, 0.15f, 0.0f, 1.0f,
                    "how much of the water colour is mixed in");
    params
        .addFloat("passes.clipOffset", &clipOffset_, 0.05f, 0.0f, 0.5f,
                  "how far each pass reaches past the plane (hides the seam)")
        .uniform = false;
    params
        .addFloat("passes.reflectionScale", &reflectionScale_, 0.5f, 0.1f, 1.0f,
                  "resolution of the reflection texture relative to the window")
        .uniform = false;
    params
        .addFloat("passes.refractionScale", &refractionScale_, 0.5f, 0.1f, 1.0f,
                  "resolution of the refraction texture relative to the window")
        .uniform = false;
    params
        .addBool("passes.insets", &showInsets_, true,
                 "show the reflection (left) and refraction (right) textures")
        .uniform = false;
    params.addColor("sun.color", &sunColor_, {1.0f, 0.96f, 0.88f}, "colour of the sunlight");
    params.addColor("sun.ambient", &sunAmbient_, {0.45f, 0.5f, 0.55f},
                    "I_global: light from the sky");
    params_ = &params;
    // The sky's faces need no GL context: made on another thread now, they are ready by the
    // time the window has opened and setup() needs them (in the browser, made then).
    skyFaces_ = inBackground(makePoolSkyFaces);
}

void PoolWater::setup(SetupContext& context) {
    shaders_ = &context.shaders;
    // The programs' variants are compiled when first drawn with (solidsProgram, skyProgram,
    // waterProgram): the first frame uses all of them, so a shader that does not compile still
    // fails at start-up, and only the variants the settings need are ever compiled.
    pool_.emplace(skyFaces_.valid() ? skyFaces_.get() : makePoolSkyFaces());
    insets_.emplace(context.shaders);
    // Both hold linear light, stored sRGB-encoded: 8 bits with the precision in the darks that
    // 8 linear bits lack (they would band there), encoded as drawn and decoded as sampled.
    reflection_.emplace(GL_SRGB8_ALPHA8);
    // The refraction's depth is a texture: a water shader may ask what lies in front.
    refraction_.emplace(GL_SRGB8_ALPHA8, Framebuffer::Depth::Texture);
}

void PoolWater::render(const Frame& frame, GpuTimer& timer) {
    beforePasses(frame, timer);
    drawPasses(frame, timer);
    drawWater(frame, timer);
    drawSky(frame, timer);
    drawInsets(frame, timer);
    afterWater(frame, timer);
}

void PoolWater::beforePasses(const Frame& /*frame*/, GpuTimer& /*timer*/) {}

void PoolWater::setPassUniforms(const Program& /*solids*/) const {}

void PoolWater::afterWater(const Frame& /*frame*/, GpuTimer& /*timer*/) {}

int PoolWater::insetsY(const Frame& /*frame*/) const {
    return 8;
}

bool PoolWater::cameraBelow(const Frame& frame) const {
    return cameraBelowWater(frame.camera->position(), water_.height);
}

bool PoolWater::cameraAtSurface(const Frame& frame) const {
    return std::abs(frame.camera->position().y - water_.height) < clipOffset();
}

PixelRect PoolWater::waterRect(const Frame& frame, const Framebuffer& target) const {
    const glm::mat4 viewProjection = frame.projection * frame.view;
    const float halfWidth = pool_->layout().halfWidth;
    const int margin =
        2 + static_cast<int>(std::ceil(lookupReach() * static_cast<float>(target.width())));
    const PixelRect rect = waterScreenRect(viewProjection, halfWidth, water_.height, target.width(),
                                           target.height(), margin);
    const float reach = surfaceReach();
    if (reach <= 0.0f) {
        return rect;
    }
    // A displaced surface lies between the plane -reach and +reach.
    return unionRect(waterScreenRect(viewProjection, halfWidth, water_.height - reach,
                                     target.width(), target.height(), margin),
                     waterScreenRect(viewProjection, halfWidth, water_.height + reach,
                                     target.width(), target.height(), margin));
}

void PoolWater::drawPasses(const Frame& frame, GpuTimer& timer) {
    const glm::vec3 eye = frame.camera->position();
    const bool below = cameraBelow(frame);
    // The framebuffers follow the window (resize() does nothing when the size is the same).
    reflection_->resize(frame.width, frame.height, reflectionScale_);
    refraction_->resize(frame.width, frame.height, refractionScale_);

    // The camera's side of the plane is mirrored; the other side is seen through it.
    const float offset = clipOffset();
    const glm::vec4 cameraSide =
        below ? clipPlaneBelow(water_.height, offset) : clipPlaneAbove(water_.height, offset);
    const glm::vec4 farSide =
        below ? clipPlaneAbove(water_.height, offset) : clipPlaneBelow(water_.height, offset);
    // Both textures are sampled only where the water lies on screen: nothing else is drawn.
    // The sky is drawn only where a pass looks into the air: the mirror from above, the view
    // through the surface from below, and the camera's own view from above (drawSky()).
    setClipDistance0(true);
    {
        auto pass = timer.pass("reflection");
        reflection_->bind();
        // A mirror flips the winding of every triangle: front faces become clockwise.
        glFrontFace(GL_CW);
        const WorldView mirrored{reflectedView(frame.view, water_.height), frame.projection,
                                 mirrorPoint(eye, water_.height), cameraSide,
                                 waterRect(frame, *reflection_)};
        drawSolids(mirrored, Pass::Reflection, below);
        if (!below) {
            pool_->drawSky(skyProgram(), mirrored);
        }
        glFrontFace(GL_CCW);
    }
    {
        auto pass = timer.pass("refraction");
        refraction_->bind();
        const WorldView beyond{frame.view, frame.projection, eye, farSide,
                               waterRect(frame, *refraction_)};
        drawSolids(beyond, Pass::Refraction, below);
        if (below) {
            pool_->drawSky(skyProgram(), beyond);
        }
    }
    frame.bindTarget();
    {
        // What lies beyond the surface is only ever seen through it (the refraction
        // texture), so the main pass draws just the camera's side. Except for a camera within
        // the clip offset of the plane (diving through it): it looks along the surface and
        // past the waves' backs into the far side, so it draws both sides.
        auto pass = timer.pass("scene");
        drawSolids({frame.view, frame.projection, eye,
                    cameraAtSurface(frame) ? kKeepEverything : cameraSide, std::nullopt},
                   Pass::Camera, below);
    }
    setClipDistance0(false);
}

void PoolWater::drawWater(const Frame& frame, GpuTimer& timer) {
    auto pass = timer.pass("water");
    const Program& surface = waterProgram(frame);
    surface.use();
    surface.setParams(*params_);
    surface.set("view", frame.view);
    surface.set("projection", frame.projection);
    surface.set("cameraBelow", cameraBelow(frame));
    surface.set("cameraPosition", frame.camera->position());
    surface.set("sun.direction", poolSunDirection());
    surface.set("poolWidth", poolWidth());
    surface.setTexture("reflectionTexture", reflection_->color(), kReflectionUnit);
    surface.setTexture("refractionTexture", refraction_->color(), kRefractionUnit);
    setWaterUniforms(surface, frame);
    drawWaterSurface(surface);
}

const Program& PoolWater::waterProgram(const Frame& /*frame*/) {
    return shaders_->load("02_reflection_refraction/water.vert",
                          "02_reflection_refraction/water.frag", shaderDefines());
}

void PoolWater::setWaterUniforms(const Program& /*water*/, const Frame& /*frame*/) const {}

void PoolWater::drawWaterSurface(const Program& /*water*/) const {
    glDisable(GL_CULL_FACE);  // seen from above and from below
    pool_->drawWaterSurface();
    glEnable(GL_CULL_FACE);
}

void PoolWater::drawSky(const Frame& frame, GpuTimer& timer) {
    // From under water the air is seen only through the surface. Except by a camera within the
    // clip offset of the plane (diving through it): past the back of a wave it may look into
    // the air, where, drawn only where nothing nearer is, the sky belongs and not the clear
    // colour.
    if (cameraBelow(frame) && !cameraAtSurface(frame)) {
        return;
    }
    auto pass = timer.pass("sky");
    // The sky is never clipped.
    pool_->drawSky(skyProgram(), {frame.view, frame.projection, frame.camera->position(),
                                  kKeepEverything, std::nullopt});
}

void PoolWater::drawInsets(const Frame& frame, GpuTimer& timer) const {
    if (!showInsets_) {
        return;
    }
    auto pass = timer.pass("insets");
    const int w = frame.width / 4;
    const int h = frame.height / 4;
    const int y = insetsY(frame);
    insets_->draw(reflection_->color(), 8, y, w, h);
    insets_->draw(refraction_->color(), 16 + w, y, w, h);
    frame.bindTarget();
}

const Program& PoolWater::solidsProgram(Side side, bool matte, bool bothSides) const {
    ShaderDefines defines;
    defines.set("WATER_SIDE", side == Side::Water)
        .set("BOTH_SIDES", bothSides)
        .set("MATTE", matte)
        .add(shaderDefines());
    return shaders_->load("02_reflection_refraction/scene.vert", sceneFragment(), defines);
}

const Program& PoolWater::skyProgram() const {
    // The sky is only ever seen through air.
    ShaderDefines defines;
    defines.set("WATER_SIDE", false).add(shaderDefines());
    return shaders_->load("02_reflection_refraction/sky.vert", skyFragment(), defines);
}

float PoolWater::tileDetail(Pass pass) const {
    // A pass drawn at a fraction s of the window's size is seen enlarged 1/s times; a texture
    // read for its own pixels would take a mip level log2(1/s) coarser than the window's
    // pixels need, and the grout between the tiles fades into them. The bias goes half way,
    // 0.5 log2(s): the window's whole level would ask the pass for lines thinner than its
    // pixels, which they hit or miss (aliasing: every few lines one darker).
    switch (pass) {
        case Pass::Reflection:
            return 0.5f * std::log2(reflectionScale_);
        case Pass::Refraction:
            return 0.5f * std::log2(refractionScale_);
        case Pass::Camera:
            break;
    }
    return 0.0f;
}

void PoolWater::drawSolids(const WorldView& world, Pass pass, bool below) {
    // What the pass looks at: the refraction the side beyond the surface, the reflection and
    // the camera's own view the camera's side.
    const Side side = (pass == Pass::Refraction) != below ? Side::Water : Side::Air;
    const bool bothSides = world.clipPlane == kKeepEverything;
    const Program& solids = solidsProgram(side, false, bothSides);
    const Program& matte = solidsProgram(side, true, bothSides);
    const Program& sky = skyProgram();
    // The parameters, the pass and the real camera's side go to all three programs: a later
    // chapter's steps of the shaders may read them.
    for (const Program* program : {&sky, &matte, &solids}) {
        program->use();
        program->setParams(*params_);
        program->set("pass", static_cast<int>(pass));
        program->set("cameraBelow", below);
        if (program != &sky) {
            program->set("tileDetail", tileDetail(pass));
            setPassUniforms(*program);
        }
    }
    pool_->drawSolids(solids, matte, world);
}

}  // namespace water
