// Chapter 08's photon caustics (shaders/08_caustics/caustics.vert, .frag) on the driver: the
// light that enters the surface all lands on the pool's net (the floor and the two walls it goes
// towards, unfolded), each cell carrying its own area. With a flat surface the floor is evenly
// lit (1 everywhere) and the total is the pool's opening; with waves the total stays the same
// while the light gathers: its peak grows. And the light the scene shader gives the floor from
// it (photon_light.glsl) is the flat water's light times what gathered: with waves the floor's
// total is the flat one's, and under flat water the floor gets (1 - F) of its dry light.
#include "chapters/03_noise/noise.hpp"
#include "chapters/03_noise/noise_texture.hpp"
#include "chapters/04_sine_waves/waves.hpp"
#include "chapters/06_fresnel_fog/fog.hpp"
#include "chapters/06_fresnel_fog/optics.hpp"
#include "chapters/07_animated_water/underwater_light.hpp"
#include "chapters/08_caustics/caustic_water.hpp"
#include "chapters/08_caustics/caustics.hpp"
#include "common/core/mesh_data.hpp"
#include "common/gl/mesh.hpp"
#include "common/gl/shader.hpp"
#include "gl_context.hpp"

#include <catch2/catch.hpp>
#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

using namespace water;

namespace {

struct Landed {
    double total = 0.0;  // sum of brightness * texel area: the light that landed, in m^2
    float peak = 0.0f;
    std::vector<float> values;
    Framebuffer texture{CausticWater::kPhotonFormat};  // the net's texture, as the chapter's
};

const glm::vec3 kToSun = glm::normalize(glm::vec3(-0.45f, 0.55f, -0.7f));  // the pool's sun

glm::vec3 flatDown() {
    return refractedSunDirection(kToSun, glm::vec3(0.0f, 1.0f, 0.0f), kIorWater);
}

// The pool of the chapters: 8 m across, its floor at -2 m, its walls 2.4 m high.
const CausticNet kNet = causticNet(4.0f, -2.0f, 2.4f, flatDown());

void setNet(const Program& program) {
    program.set("net.halfWidth", kNet.halfWidth);
    program.set("net.floorY", kNet.floorY);
    program.set("net.wallHeight", kNet.wallHeight);
    program.set("net.signs", kNet.signs);
}

// The photon pass of a 64 x 64 grid over an 8 m pool at y = 0 onto the floor at y = -2, into a
// 128 x 128 texture, with the height volume `heights` (32 x 32 texels) at slice coordinate 0.3
// scaled by `height` metres.
Landed landLight(const NoiseTexture& heights, float height) {
    const Framebuffer map = test::drawHeightMap(heights.texture(), 32, 32, 0.3f);
    ShaderLibrary shaders(test::shaderRoot(), test::shaderRoot() + "/08_caustics");
    const Program& pass = shaders.load("08_caustics/caustics.vert", "08_caustics/caustics.frag");
    const float poolWidth = 8.0f;
    const int resolution = 128;
    Landed landed;
    Framebuffer& target = landed.texture;
    target.resize(resolution, resolution);
    target.bind();
    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE);
    pass.use();
    map.color().bind(0);
    pass.set("heightMap", 0);
    pass.set("sun.direction", kToSun);
    pass.set("water.height", 0.0f);
    pass.set("water.ior", kIorWater);
    pass.set("waves.height", height);
    pass.set("noise.tiles", 1.0f);
    pass.set("poolWidth", poolWidth);
    setNet(pass);
    pass.set("heightMean", 0.5f);
    pass.set("field.poolWidth", poolWidth);
    pass.set("field.heightScale", height);
    pass.set("field.mean", 0.5f);
    pass.set("field.slice", 0.3f);
    pass.set("normals.step", 1.0f);
    pass.set("caustics.shadows", false);
    const float texel = netSide(kNet) / static_cast<float>(resolution);
    pass.set("texelArea", texel * texel);
    const Mesh grid(makeGrid(poolWidth, poolWidth, 64, 64));
    grid.draw();
    glDisable(GL_BLEND);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_CULL_FACE);

    std::vector<float> rgba(static_cast<std::size_t>(resolution * resolution) * 4);
    glReadPixels(0, 0, resolution, resolution, GL_RGBA, GL_FLOAT, rgba.data());
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    target.color().setSampling(GL_LINEAR, GL_CLAMP_TO_EDGE);
    for (std::size_t i = 0; i < rgba.size(); i += 4) {
        landed.values.push_back(rgba[i]);
        landed.total += static_cast<double>(rgba[i]) * texel * texel;
        landed.peak = std::max(landed.peak, rgba[i]);
    }
    return landed;
}

}  // namespace

TEST_CASE(
    "caustics: the light that enters all lands, evenly for a flat surface, gathered by "
    "waves",
    "[gl][caustics]") {
    test::requireGlContext();
    const NoiseSize size{32, 32, 32};
    const RandomLattice lattice(size, 42);
    NoiseTexture texture;
    const WaveSliceMixer mixer(size, paperWaves(), WaveVolumeParams{8.0f, 2.0f, 0.75f});
    texture.build(lattice, 8, [&](int z, float* slice) { mixer.mix(z, slice); });

    // The flat surface: every ray bends the same way, and all the light of the pool's 8 x 8 m
    // opening lands on the floor or on the two walls the light goes towards.
    const double expected = 64.0;
    const Landed flat = landLight(texture, 0.0f);
    INFO("flat: total " << flat.total << " m^2, expected " << expected << ", peak " << flat.peak);
    CHECK(flat.total == Approx(expected).epsilon(0.01));
    // On the floor it is lit evenly where it is lit: beyond the band along the walls it leaves
    // unlit, as wide as the flat light moves on its way down (the edge texels, partly covered,
    // in between).
    const glm::vec3 down = flatDown();
    const glm::vec2 shift = glm::vec2(down.x, down.z) * (2.0f / -down.y);
    const int resolution = 128;
    int floor = 0;
    int even = 0;
    for (int j = 0; j < resolution; ++j) {
        for (int i = 0; i < resolution; ++i) {
            const glm::vec2 net =
                (glm::vec2(i, j) + 0.5f) / static_cast<float>(resolution) * netSide(kNet) -
                kNet.halfWidth;
            if (net.x > -3.9f + shift.x && net.x < 3.9f && net.y > -3.9f + shift.y &&
                net.y < 3.9f) {
                ++floor;
                const float v = flat.values[static_cast<std::size_t>(j * resolution + i)];
                even += std::abs(v - 1.0f) < 0.01f ? 1 : 0;
            }
        }
    }
    CHECK(static_cast<double>(even) / floor > 0.98);

    // Waves: the same light, gathered in places.
    const Landed waves = landLight(texture, 0.25f);
    INFO("waves: total " << waves.total << " m^2, peak " << waves.peak);
    CHECK(waves.total == Approx(flat.total).epsilon(0.02));
    CHECK(waves.peak > 1.5f);
}

namespace {

// The floor's irradiance from the scene shader's photon light (photon_light.glsl) at floor
// points, with the net's texture `landed`: light * N.L, for unit sunlight, no absorption.
std::vector<glm::vec4> floorLight(const Landed& landed, const std::vector<glm::vec4>& points) {
    return test::evaluateGlsl(
        "08_caustics/photon_light.glsl",
        "vec3 toSun;\n"
        "    vec3 light = photonSunLight(in0.xyz, vec3(0.0, 1.0, 0.0), toSun);\n"
        "    result = vec4(light * max(toSun.y, 0.0), onNet(in0.xyz, vec3(0.0, 1.0, 0.0)));",
        {points}, "", [&](const Program& program, int unit) {
            program.setTexture("causticsTexture", landed.texture.color(), unit);
            program.set("sun.direction", kToSun);
            program.set("sun.color", glm::vec3(1.0f));
            program.set("water.height", 0.0f);
            program.set("water.ior", kIorWater);
            program.set("underwater.absorption", 0.0f);
            program.set("caustics.tint", glm::vec3(1.0f));
            program.set("caustics.intensity", 1.0f);
            setNet(program);
        });
}

}  // namespace

TEST_CASE("caustics: the floor gets the light that gathered, each ray counted once",
          "[gl][caustics]") {
    test::requireGlContext();
    const NoiseSize size{32, 32, 32};
    const RandomLattice lattice(size, 42);
    NoiseTexture texture;
    const WaveSliceMixer mixer(size, poolWaves(), WaveVolumeParams{8.0f, 2.0f, 0.75f});
    texture.build(lattice, 8, [&](int z, float* slice) { mixer.mix(z, slice); });
    // The open floor, away from the walls and the band next to the walls the light leaves
    // unlit (the flat light lands 1.6 m further along the sun's way).
    std::vector<glm::vec4> points;
    for (int j = 0; j < 96; ++j) {
        for (int i = 0; i < 96; ++i) {
            const float x = -2.0f + 5.5f * (static_cast<float>(i) + 0.5f) / 96.0f;
            const float z = -2.0f + 5.5f * (static_cast<float>(j) + 0.5f) / 96.0f;
            points.emplace_back(x, -2.0f, z, 0.0f);
        }
    }
    const std::vector<glm::vec4> flat = floorLight(landLight(texture, 0.0f), points);
    const std::vector<glm::vec4> waves = floorLight(landLight(texture, 0.25f), points);
    // Under flat water: the dry floor's cos(theta_i) less the reflected part, (1 - F), and not
    // more (lit by the refracted N.L alone it was 1.35 times the dry floor's light).
    const double dry = kToSun.y;
    const double expected = sunTransmittance(kToSun, glm::vec3(0.0f, 1.0f, 0.0f), kIorWater) * dry;
    double flatTotal = 0.0;
    double wavesTotal = 0.0;
    float darkest = 1.0f;
    for (std::size_t i = 0; i < points.size(); ++i) {
        REQUIRE(flat[i].w == 1.0f);  // on the net
        CHECK(flat[i].x == Approx(expected).epsilon(0.01));
        flatTotal += flat[i].x;
        wavesTotal += waves[i].x;
        darkest = std::min(darkest, waves[i].x);
    }
    INFO("flat " << flatTotal << ", waves " << wavesTotal << ", dry "
                 << dry * static_cast<double>(points.size()));
    CHECK(flatTotal < dry * static_cast<double>(points.size()));
    // With waves the light moves about but none is made or lost: the same total within 2%,
    // and nowhere less than none.
    CHECK(wavesTotal == Approx(flatTotal).epsilon(0.02));
    CHECK(darkest >= 0.0f);
}
