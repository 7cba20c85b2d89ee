// Chapter 08's photon caustics (shaders/08_caustics/caustics.vert, .frag) on the driver: the
// light that enters the surface all lands on the floor's texture, each cell carrying its own
// area. With a flat surface the floor is evenly lit (1 everywhere the light lands) and the total
// is the area the pool's opening lands on; with waves the total stays the same while the light
// gathers: its peak grows.
#include "chapters/03_noise/noise.hpp"
#include "chapters/03_noise/noise_texture.hpp"
#include "chapters/04_sine_waves/waves.hpp"
#include "chapters/06_fresnel_fog/optics.hpp"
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
};

// The photon pass of a 64 x 64 grid over an 8 m pool at y = 0 onto the floor at y = -2, into a
// 128 x 128 texture, with the height volume `heights` (32 x 32 texels) at slice coordinate 0.3
// scaled by `height` metres.
Landed landLight(const NoiseTexture& heights, float height) {
    const Framebuffer map = test::drawHeightMap(heights.texture(), 32, 32, 0.3f);
    ShaderLibrary shaders(test::shaderRoot(), test::shaderRoot() + "/08_caustics");
    const Program& pass = shaders.load("08_caustics/caustics.vert", "08_caustics/caustics.frag");
    const float poolWidth = 8.0f;
    const int resolution = 128;
    Framebuffer target(GL_RGBA32F);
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
    pass.set("sun.direction", glm::normalize(glm::vec3(-0.45f, 0.55f, -0.7f)));
    pass.set("water.height", 0.0f);
    pass.set("water.ior", kIorWater);
    pass.set("waves.height", height);
    pass.set("noise.tiles", 1.0f);
    pass.set("poolWidth", poolWidth);
    pass.set("floorY", -2.0f);
    pass.set("heightMean", 0.5f);
    pass.set("field.poolWidth", poolWidth);
    pass.set("field.heightScale", height);
    pass.set("field.mean", 0.5f);
    pass.set("field.slice", 0.3f);
    pass.set("normals.step", 1.0f);
    pass.set("caustics.shadows", false);
    const float texel = poolWidth / static_cast<float>(resolution);
    pass.set("texelArea", texel * texel);
    const Mesh grid(makeGrid(poolWidth, poolWidth, 64, 64));
    grid.draw();
    glDisable(GL_BLEND);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_CULL_FACE);

    Landed landed;
    std::vector<float> rgba(static_cast<std::size_t>(resolution * resolution) * 4);
    glReadPixels(0, 0, resolution, resolution, GL_RGBA, GL_FLOAT, rgba.data());
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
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
    const WaveSliceMixer mixer(size, seedWaves(), WaveVolumeParams{8.0f, 2.0f, 0.75f});
    texture.build(lattice, 8, [&](int z, float* slice) { mixer.mix(z, slice); });

    // The flat surface: every ray bends the same way, so the pool's opening lands as a square
    // shifted by depth * tan(refracted angle) along the sun's way; inside the floor's texture it
    // covers (8 - |dx|)(8 - |dz|), evenly lit.
    const glm::vec3 toSun = glm::normalize(glm::vec3(-0.45f, 0.55f, -0.7f));
    const glm::vec3 down = glm::refract(-toSun, glm::vec3(0.0f, 1.0f, 0.0f), 1.0f / kIorWater);
    const glm::vec2 shift = glm::vec2(down.x, down.z) * (2.0f / -down.y);
    const double expected = (8.0 - std::abs(shift.x)) * (8.0 - std::abs(shift.y));
    const Landed flat = landLight(texture, 0.0f);
    INFO("flat: total " << flat.total << " m^2, expected " << expected << ", peak " << flat.peak);
    CHECK(flat.total == Approx(expected).epsilon(0.01));
    // Where it is lit, it is lit evenly (the edge texels, partly covered, in between).
    int lit = 0;
    int even = 0;
    for (float v : flat.values) {
        lit += v > 0.01f ? 1 : 0;
        even += std::abs(v - 1.0f) < 0.01f ? 1 : 0;
    }
    CHECK(flat.peak == Approx(1.0f).margin(0.01));
    CHECK(static_cast<double>(even) / lit > 0.95);

    // Waves: the same light, gathered in places.
    const Landed waves = landLight(texture, 0.25f);
    INFO("waves: total " << waves.total << " m^2, peak " << waves.peak);
    CHECK(waves.total == Approx(flat.total).epsilon(0.02));
    CHECK(waves.peak > 1.5f);
}
