// The course paper's light bands and refracted-light caustics: hand-made cases and an energy test
// on a CPU grid of surface cells (the oracle for chapter 08's GL pass).
#include "chapters/08_caustics/caustics.hpp"

#include "chapters/06_fresnel_fog/optics.hpp"
#include "chapters/07_animated_water/underwater_light.hpp"

#include <catch2/catch.hpp>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

using namespace water;

TEST_CASE("the course paper's light band at chosen noise values", "[caustics]") {
    CHECK(lightBand(0.0f, 4.0f) == 1.0f);
    CHECK(lightBand(0.25f, 4.0f) == Approx(0.0f).margin(1e-12));  // |sin(pi/2)| = 1
    CHECK(lightBand(0.5f, 4.0f) == Approx(1.0f).margin(1e-6));    // sin(pi) = 0
    CHECK(lightBand(0.75f, 4.0f) == Approx(0.0f).margin(1e-12));
    // |sin(pi/4)| = 0.7071068: (0.2928932)^4 = 0.0073593
    CHECK(lightBand(0.125f, 4.0f) == Approx(0.0073593f).epsilon(1e-4));
    // |sin(0.1 pi)| = 0.3090170: (0.6909830)^4 = 0.2279657
    CHECK(lightBand(0.05f, 4.0f) == Approx(0.2279657f).epsilon(1e-4));
    // Periodic in the noise with period 1/2, and even.
    for (float n : {0.03f, 0.11f, 0.2f, 0.37f}) {
        CHECK(lightBand(n + 0.5f, 4.0f) == Approx(lightBand(n, 4.0f)).margin(1e-5));
        CHECK(lightBand(-n, 4.0f) == Approx(lightBand(n, 4.0f)).margin(1e-6));
    }
    // Sharpness 1 is the bare 1 - |sin|.
    CHECK(lightBand(0.05f, 1.0f) == Approx(0.6909830f).epsilon(1e-5));
}

TEST_CASE("a larger sharpness gives thinner bands", "[caustics]") {
    // Measure the full width at half maximum of the band at noise 0 by scanning, and compare it
    // with asin(1 - 2^(-1/s)) / pi: 1/6 at s = 1, 0.0946 at 2, 0.0509 at 4, 0.0264 at 8.
    const float expected[] = {1.0f / 6.0f, 0.0946180f, 0.0508604f, 0.0264489f};
    const float sharpness[] = {1.0f, 2.0f, 4.0f, 8.0f};
    float previous = 1.0f;
    for (int k = 0; k < 4; ++k) {
        float halfWidth = 0.0f;
        for (int i = 0; i <= 250000; ++i) {
            const float x = 1e-6f * static_cast<float>(i);
            if (lightBand(x, sharpness[k]) < 0.5f) {
                halfWidth = x;
                break;
            }
        }
        INFO("sharpness " << sharpness[k]);
        CHECK(2.0f * halfWidth == Approx(expected[k]).margin(1e-5));
        CHECK(lightBandHalfMaxWidth(sharpness[k]) == Approx(expected[k]).epsilon(1e-5));
        CHECK(expected[k] < previous);
        previous = expected[k];
    }
}

TEST_CASE("the band lookup scales the position by w, and bands add with a clamp", "[caustics]") {
    const glm::vec2 p = bandLookupPosition({0.3f, -0.2f}, kPaperBandFrequency);
    CHECK(p.x == Approx(2.4f));
    CHECK(p.y == Approx(-1.6f));
    // (0.5, 0.6, 0.95) + 0.5 * 0.4 * (1, 0.9, 0.8) = (0.7, 0.78, 1.11), the last clamped to 1.
    const glm::vec3 c = addCaustics({0.5f, 0.6f, 0.95f}, 0.5f, 0.4f, {1.0f, 0.9f, 0.8f});
    CHECK(c.r == Approx(0.7f));
    CHECK(c.g == Approx(0.78f));
    CHECK(c.b == 1.0f);
    const glm::vec3 none = addCaustics({0.5f, 0.6f, 0.95f}, 0.0f, 0.4f, {1.0f, 0.9f, 0.8f});
    CHECK(none.g == Approx(0.6f));
}

TEST_CASE("projecting a point along a direction onto a horizontal plane", "[caustics]") {
    // From (1, 0.5, 2) along (0.3, -0.6, 0.1) to y = -1.5: t = (-1.5 - 0.5) / -0.6 = 3.3333333,
    // so (1 + 1, -1.5, 2 + 0.3333333).
    const glm::vec3 q = projectToPlane({1.0f, 0.5f, 2.0f}, {0.3f, -0.6f, 0.1f}, -1.5f);
    CHECK(q.x == Approx(2.0f));
    CHECK(q.y == Approx(-1.5f));
    CHECK(q.z == Approx(2.3333333f));
    // The sun overhead through a flat surface lands straight below.
    const glm::vec3 up(0.0f, 1.0f, 0.0f);
    const glm::vec3 below = causticLandingPoint({0.4f, 0.0f, -0.7f}, up, up, kIorWater, -2.0f);
    CHECK(glm::length(below - glm::vec3(0.4f, -2.0f, -0.7f)) < 1e-6f);
    // The sun at 45 degrees: tan 32.04 degrees = 0.6257609 per unit of depth, away from it.
    const float s = std::sqrt(0.5f);
    const glm::vec3 slanted =
        causticLandingPoint({0.0f, 0.0f, 0.0f}, up, {s, s, 0.0f}, kIorWater, -2.0f);
    CHECK(slanted.x == Approx(-1.2515218f).epsilon(1e-5));
    // A horizontal direction does not divide by zero.
    CHECK(std::isfinite(projectToPlane({0.0f, 1.0f, 0.0f}, {1.0f, 0.0f, 0.0f}, 0.0f).x));
}

TEST_CASE("signed horizontal areas", "[caustics]") {
    const glm::vec3 a(0, 0, 0), b(1, 0, 0), c(1, 0, 1), d(0, 0, 1);
    CHECK(horizontalTriangleArea(a, b, d) == Approx(0.5f));  // +x then +z: positive
    CHECK(horizontalTriangleArea(a, d, b) == Approx(-0.5f));
    CHECK(horizontalQuadArea(a, b, c, d) == Approx(1.0f));
    CHECK(horizontalQuadArea(a, d, c, b) == Approx(-1.0f));
    // Heights do not matter: a bent quad's area is the area of its shadow from above.
    CHECK(horizontalQuadArea({0, 0.3f, 0}, {1, -0.2f, 0}, {1, 0.9f, 1}, {0, 0, 1}) == Approx(1.0f));
    // A quad is its two triangles: (0,0) (2,0) (3,3) (0,2): 3 + 3 = 6 (shoelace:
    // (0*0 - 2*0) + (2*3 - 3*0) + (3*2 - 0*3) + (0*0 - 0*2) = 12, halved). The parallelogram
    // on its first two edges would say 4.
    const glm::vec3 p(0, 0, 0), q(2, 0, 0), r(3, 0, 3), t(0, 0, 2);
    CHECK(horizontalQuadArea(p, q, r, t) == Approx(6.0f));
    CHECK(horizontalTriangleArea(p, q, r) == Approx(3.0f));
    CHECK(horizontalTriangleArea(p, r, t) == Approx(3.0f));
    CHECK(parallelogramArea({2.0f, 0.5f}, {-0.5f, 1.0f}) == Approx(2.25f));  // 2 + 0.25
    CHECK(parallelogramArea({-0.5f, 1.0f}, {2.0f, 0.5f}) == Approx(2.25f));
}

TEST_CASE("a cell's brightness is its surface area over its landed area", "[caustics]") {
    // A unit cell at y = 0 whose corner rays aim at a square of side s on the floor y = -1.
    const std::array<glm::vec3, 4> corners = {glm::vec3(-0.5f, 0, -0.5f), glm::vec3(0.5f, 0, -0.5f),
                                              glm::vec3(0.5f, 0, 0.5f), glm::vec3(-0.5f, 0, 0.5f)};
    auto aimedAt = [&](float side) {
        std::array<glm::vec3, 4> directions;
        for (std::size_t i = 0; i < 4; ++i) {
            const glm::vec3 target(corners[i].x * side, -1.0f, corners[i].z * side);
            directions[i] = glm::normalize(target - corners[i]);
        }
        return causticCell(corners, directions, -1.0f, 1000.0f);
    };
    const CausticCell parallel = aimedAt(1.0f);
    CHECK(parallel.surfaceArea == Approx(1.0f));
    CHECK(parallel.landedArea == Approx(1.0f));
    CHECK(parallel.brightness == Approx(1.0f));
    const CausticCell converging = aimedAt(0.5f);  // lands on 0.5 x 0.5 = 0.25: four times
    CHECK(converging.landedArea == Approx(0.25f));
    CHECK(converging.brightness == Approx(4.0f));
    CHECK(converging.landed[2].x == Approx(0.25f));
    const CausticCell diverging = aimedAt(2.0f);  // lands on 2 x 2 = 4: a quarter
    CHECK(diverging.brightness == Approx(0.25f));
    const CausticCell folded = aimedAt(-0.5f);  // the rays cross: the cell lands mirrored
    CHECK(folded.landedArea == Approx(0.25f));  // mirrored twice (x and z): same sign
    const CausticCell focus = aimedAt(0.0f);    // all rays meet at a point
    CHECK(focus.landedArea == Approx(0.0f).margin(1e-7));
    CHECK(focus.brightness == 1000.0f);  // the cap
    // One axis mirrored flips the sign; the brightness uses the magnitude.
    CHECK(causticBrightness(1.0f, -0.5f, 100.0f) == Approx(2.0f));
    CHECK(causticBrightness(1.0f, 0.005f, 100.0f) == 100.0f);
}

namespace {

// A wavy surface with its analytic normal: three sines.
struct Waves {
    float scale = 1.0f;  // 0 = flat
    float height(float x, float z) const {
        return scale * (0.06f * std::sin(2.1f * x + 0.7f * z) +
                        0.04f * std::sin(-1.3f * x + 2.9f * z + 1.0f) +
                        0.02f * std::sin(4.7f * x - 3.1f * z + 2.0f));
    }
    glm::vec3 normal(float x, float z) const {
        const float c1 = 0.06f * std::cos(2.1f * x + 0.7f * z);
        const float c2 = 0.04f * std::cos(-1.3f * x + 2.9f * z + 1.0f);
        const float c3 = 0.02f * std::cos(4.7f * x - 3.1f * z + 2.0f);
        const float dx = scale * (2.1f * c1 - 1.3f * c2 + 4.7f * c3);
        const float dz = scale * (0.7f * c1 + 2.9f * c2 - 3.1f * c3);
        return glm::normalize(glm::vec3(-dx, 1.0f, -dz));
    }
};

struct GridResult {
    double incidentFlux = 0.0;  // sum of surface cell areas
    double floorFlux = 0.0;     // sum of brightness * |landed area|
    double landedSigned = 0.0;  // sum of signed landed areas
    double boundaryArea = 0.0;  // area inside the landed image of the grid's boundary
    float minBrightness = 1e9f;
    float maxBrightness = 0.0f;
    int folded = 0;
};

// Projects an n x n grid of cells over [-2, 2]^2 along the refracted sun direction of each
// vertex onto the floor y = -2.
GridResult causticsOnGrid(const Waves& waves, glm::vec3 toSun, int n) {
    const float size = 4.0f / static_cast<float>(n);
    auto vertex = [&](int i, int j) {
        const float x = -2.0f + size * static_cast<float>(i);
        const float z = -2.0f + size * static_cast<float>(j);
        return glm::vec3(x, waves.height(x, z), z);
    };
    auto direction = [&](int i, int j) {
        const glm::vec3 p = vertex(i, j);
        return refractedSunDirection(toSun, waves.normal(p.x, p.z), kIorWater);
    };
    GridResult r;
    for (int i = 0; i < n; ++i) {
        for (int j = 0; j < n; ++j) {
            const std::array<glm::vec3, 4> corners = {vertex(i, j), vertex(i + 1, j),
                                                      vertex(i + 1, j + 1), vertex(i, j + 1)};
            const std::array<glm::vec3, 4> directions = {
                direction(i, j), direction(i + 1, j), direction(i + 1, j + 1), direction(i, j + 1)};
            const CausticCell cell = causticCell(corners, directions, -2.0f, 1e6f);
            r.incidentFlux += static_cast<double>(std::abs(cell.surfaceArea));
            r.floorFlux += static_cast<double>(cell.brightness * std::abs(cell.landedArea));
            r.landedSigned += static_cast<double>(cell.landedArea);
            r.minBrightness = std::min(r.minBrightness, cell.brightness);
            r.maxBrightness = std::max(r.maxBrightness, cell.brightness);
            r.folded += cell.landedArea < 0.0f ? 1 : 0;
        }
    }
    // The landed boundary loop (i, then j, back), by the shoelace formula: independent of the
    // cells, it must equal the sum of their signed areas, as interior edges cancel.
    std::vector<glm::ivec2> loop;
    for (int i = 0; i < n; ++i)
        loop.emplace_back(i, 0);
    for (int j = 0; j < n; ++j)
        loop.emplace_back(n, j);
    for (int i = n; i > 0; --i)
        loop.emplace_back(i, n);
    for (int j = n; j > 0; --j)
        loop.emplace_back(0, j);
    double twiceArea = 0.0;
    for (std::size_t k = 0; k < loop.size(); ++k) {
        const glm::ivec2 a = loop[k];
        const glm::ivec2 b = loop[(k + 1) % loop.size()];
        const glm::vec3 pa = projectToPlane(vertex(a.x, a.y), direction(a.x, a.y), -2.0f);
        const glm::vec3 pb = projectToPlane(vertex(b.x, b.y), direction(b.x, b.y), -2.0f);
        twiceArea += static_cast<double>(pa.x) * pb.z - static_cast<double>(pb.x) * pa.z;
    }
    r.boundaryArea = 0.5 * twiceArea;
    return r;
}

}  // namespace

// The area ratio on a CPU grid. Each cell's light is (|S| / |L|) |L| = |S| by construction, so
// the totals below cannot fail on conservation itself: they guard the bookkeeping (areas and
// signs). What the GL test "caustics: the light that enters all lands, evenly for a flat surface,
// gathered by waves" (tests/gl/test_caustics_energy.cpp) proves on the driver, this shows by
// hand: flat water lights the floor evenly, the landed cells tile it without gaps, and higher
// waves focus more.
TEST_CASE(
    "refracted-light caustics on a CPU grid: even under flat water, cells that tile, "
    "waves that focus",
    "[caustics]") {
    const float elevation = glm::radians(60.0f);
    const float azimuth = glm::radians(30.0f);
    const glm::vec3 toSun(std::cos(elevation) * std::cos(azimuth), std::sin(elevation),
                          std::cos(elevation) * std::sin(azimuth));

    SECTION("a flat surface lights the floor uniformly") {
        const GridResult flat = causticsOnGrid(Waves{0.0f}, toSun, 64);
        CHECK(flat.minBrightness == Approx(1.0f).epsilon(1e-4));
        CHECK(flat.maxBrightness == Approx(1.0f).epsilon(1e-4));
        CHECK(flat.incidentFlux == Approx(16.0).epsilon(1e-6));
        CHECK(flat.floorFlux == Approx(16.0).epsilon(1e-5));
        CHECK(flat.boundaryArea == Approx(16.0).epsilon(1e-5));
    }
    SECTION("waves focus the light but keep its total") {
        const GridResult waves = causticsOnGrid(Waves{1.0f}, toSun, 64);
        INFO("brightness from " << waves.minBrightness << " to " << waves.maxBrightness << ", "
                                << waves.folded << " folded cells");
        // Each cell carries its own flux (true by construction: a check of the bookkeeping).
        CHECK(waves.floorFlux == Approx(waves.incidentFlux).epsilon(1e-5));
        // The landed cells tile the floor without gaps or overlaps (the signed areas add up to
        // the region inside the landed boundary).
        CHECK(waves.landedSigned == Approx(waves.boundaryArea).epsilon(1e-4));
        // Measured: brightness from 0.535 to 3.71, no folds at this amplitude.
        CHECK(waves.maxBrightness > 3.5f);
        CHECK(waves.minBrightness < 0.6f);
        CHECK(waves.folded == 0);
    }
    SECTION("higher waves focus more") {
        const GridResult low = causticsOnGrid(Waves{0.5f}, toSun, 64);
        const GridResult high = causticsOnGrid(Waves{1.0f}, toSun, 64);
        CHECK(high.maxBrightness > low.maxBrightness);
        CHECK(low.maxBrightness > 1.2f);
        CHECK(low.floorFlux == Approx(low.incidentFlux).epsilon(1e-5));
    }
}

// A ripple h = A sin(k x) under an overhead sun is a row of lenses. For small slopes a ray
// leaves the surface (1 - 1/n) h'(x) off the vertical, so at depth D it lands at
// x + D (1 - 1/n) h'(x), and a strip dx lands on (1 + D (1 - 1/n) h''(x)) dx. Under a crest,
// h'' = -A k^2: the light gathers by 1 / (1 - D / Df), focused at Df = 1 / ((1 - 1/n) A k^2).
// A 5 cm ripple of 1 m focuses at 2.03 m under an overhead sun. This pool's sun is 56.5 degrees
// from the vertical: the same ripple then focuses nearer, at 0.66-1.08 m by its direction
// (docs/08_caustics.md).
TEST_CASE("a ripple focuses the sun at the depth a thin lens predicts", "[caustics]") {
    const float amplitude = 0.05f;
    const float k = 2.0f * 3.14159265f;  // a wavelength of 1 m
    const float focalDepth = 1.0f / ((1.0f - 1.0f / kIorWater) * amplitude * k * k);
    CHECK(focalDepth == Approx(2.028f).epsilon(1e-3));

    const glm::vec3 overhead(0.0f, 1.0f, 0.0f);
    // The cell of width 2 mm centred on the crest at x = 1/4 m, 1 m long in z.
    auto brightnessUnderCrest = [&](float depth) {
        const float half = 0.001f;
        const float crest = 0.25f;
        std::array<glm::vec3, 4> corners;
        std::array<glm::vec3, 4> directions;
        const float xs[4] = {crest - half, crest + half, crest + half, crest - half};
        const float zs[4] = {0.0f, 0.0f, 1.0f, 1.0f};
        for (std::size_t i = 0; i < 4; ++i) {
            const float x = xs[i];
            corners[i] = glm::vec3(x, amplitude * std::sin(k * x), zs[i]);
            const glm::vec3 normal =
                glm::normalize(glm::vec3(-amplitude * k * std::cos(k * x), 1.0f, 0.0f));
            directions[i] = refractedSunDirection(overhead, normal, kIorWater);
        }
        return causticCell(corners, directions, -depth, 1e6f).brightness;
    };
    // D is the distance from the crest (5 cm above the plane) to the floor. At the crest the
    // slope is 0, so the small-slope law is exact there to first order: measured within 3e-5.
    for (const float share : {0.25f, 0.5f, 0.75f, 0.9f}) {
        INFO("depth " << share << " Df");
        CHECK(brightnessUnderCrest(share * focalDepth - amplitude) ==
              Approx(1.0f / (1.0f - share)).epsilon(1e-3));
    }
    // Past the focus the rays have crossed: the strip lands mirrored and spreads again.
    CHECK(brightnessUnderCrest(2.0f * focalDepth - amplitude) == Approx(1.0f).epsilon(1e-3));
}
