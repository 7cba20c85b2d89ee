#include <catch2/catch.hpp>

#include <cmath>
#include <stdexcept>

#include <glm/glm.hpp>

#include "common/core/mesh_data.hpp"

using water::MeshData;
using water::Vertex;

namespace {

constexpr float kEps = 1e-4f;

void checkIndicesInRange(const MeshData& mesh) {
    REQUIRE(mesh.indices.size() % 3 == 0);
    for (std::uint32_t index : mesh.indices) {
        REQUIRE(index < mesh.vertices.size());
    }
}

void checkUnitNormalsAndUv(const MeshData& mesh) {
    for (const Vertex& v : mesh.vertices) {
        REQUIRE(glm::length(v.normal) == Approx(1.0f).margin(kEps));
        REQUIRE(v.uv.x >= 0.0f);
        REQUIRE(v.uv.x <= 1.0f);
        REQUIRE(v.uv.y >= 0.0f);
        REQUIRE(v.uv.y <= 1.0f);
    }
}

// Every triangle must be non-degenerate and wound counter-clockwise seen from
// the side its vertex normals point to: the geometric normal
// cross(b - a, c - a) must agree with the averaged vertex normal.
void checkCounterClockwiseFromOutside(const MeshData& mesh) {
    for (std::size_t t = 0; t < mesh.indices.size(); t += 3) {
        const Vertex& a = mesh.vertices[mesh.indices[t]];
        const Vertex& b = mesh.vertices[mesh.indices[t + 1]];
        const Vertex& c = mesh.vertices[mesh.indices[t + 2]];
        const glm::vec3 geometric = glm::cross(b.position - a.position, c.position - a.position);
        REQUIRE(glm::length(geometric) > 1e-8f);
        REQUIRE(glm::dot(geometric, a.normal + b.normal + c.normal) > 0.0f);
    }
}

void checkCommon(const MeshData& mesh) {
    checkIndicesInRange(mesh);
    checkUnitNormalsAndUv(mesh);
    checkCounterClockwiseFromOutside(mesh);
}

}  // namespace

TEST_CASE("makeGrid counts, layout and winding", "[mesh]") {
    // 4 x 3 cells -> (4+1)*(3+1) = 20 vertices, 4*3 quads * 6 = 72 indices.
    const MeshData grid = water::makeGrid(8.0f, 6.0f, 4, 3);
    REQUIRE(grid.vertices.size() == 20);
    REQUIRE(grid.indices.size() == 72);
    checkCommon(grid);

    for (const Vertex& v : grid.vertices) {
        REQUIRE(v.position.y == 0.0f);
        REQUIRE(v.normal == glm::vec3(0, 1, 0));
        // x spans -4..4, z spans -3..3, so u = (x + 4) / 8 and v = (z + 3) / 6.
        REQUIRE(v.uv.x == Approx((v.position.x + 4.0f) / 8.0f).margin(kEps));
        REQUIRE(v.uv.y == Approx((v.position.z + 3.0f) / 6.0f).margin(kEps));
    }
    // First vertex is the (-x,-z) corner, last the (+x,+z) corner.
    REQUIRE(grid.vertices.front().position == glm::vec3(-4.0f, 0.0f, -3.0f));
    REQUIRE(grid.vertices.back().position == glm::vec3(4.0f, 0.0f, 3.0f));
    // Vertex 1 is one cell (8/4 = 2) along +x: x = -4 + 2 = -2, u = 1/4.
    REQUIRE(grid.vertices[1].position.x == Approx(-2.0f));
    REQUIRE(grid.vertices[1].uv.x == Approx(0.25f));

    // Front faces are seen from +Y: every geometric normal points up.
    for (std::size_t t = 0; t < grid.indices.size(); t += 3) {
        const glm::vec3 a = grid.vertices[grid.indices[t]].position;
        const glm::vec3 b = grid.vertices[grid.indices[t + 1]].position;
        const glm::vec3 c = grid.vertices[grid.indices[t + 2]].position;
        REQUIRE(glm::cross(b - a, c - a).y > 0.0f);
    }

    const MeshData single = water::makeGrid(1.0f, 1.0f, 1, 1);
    REQUIRE(single.vertices.size() == 4);
    REQUIRE(single.indices.size() == 6);
}

TEST_CASE("makeCube counts, normals and winding", "[mesh]") {
    const MeshData cube = water::makeCube(2.0f);
    REQUIRE(cube.vertices.size() == 24);
    REQUIRE(cube.indices.size() == 36);
    checkCommon(cube);

    int facesPerAxisSign[6] = {0, 0, 0, 0, 0, 0};
    for (const Vertex& v : cube.vertices) {
        // Size 2 -> every coordinate is +-1, and the normal's axis coordinate
        // equals the normal's sign (the vertex lies on that face).
        for (int axis = 0; axis < 3; ++axis) {
            REQUIRE(std::abs(v.position[axis]) == Approx(1.0f));
        }
        REQUIRE(glm::dot(v.normal, v.position) > 0.0f);  // outward from centre
        // The normal is an axis: exactly one component is +-1.
        int axis = -1;
        for (int k = 0; k < 3; ++k) {
            if (std::abs(v.normal[k]) > 0.5f) {
                axis = k;
            }
        }
        REQUIRE(axis >= 0);
        REQUIRE(v.position[axis] == Approx(v.normal[axis]));
        ++facesPerAxisSign[2 * axis + (v.normal[axis] > 0.0f ? 0 : 1)];
    }
    for (int count : facesPerAxisSign) {
        REQUIRE(count == 4);  // 4 vertices per face, 6 faces
    }

    // uv corners 0/1 only, each face uses all four.
    for (const Vertex& v : cube.vertices) {
        REQUIRE((v.uv.x == 0.0f || v.uv.x == 1.0f));
        REQUIRE((v.uv.y == 0.0f || v.uv.y == 1.0f));
    }
}

TEST_CASE("makeUvSphere counts, radius and winding", "[mesh]") {
    // 8 slices, 4 stacks: (8+1)*(4+1) = 45 vertices;
    // triangles: 2 per quad in the 2 inner bands + 1 per quad in the 2 polar
    // bands = 8*(2*2 + 2) = 48 triangles = 144 indices = 6*8*(4-1).
    const float radius = 1.5f;
    const MeshData sphere = water::makeUvSphere(radius, 8, 4);
    REQUIRE(sphere.vertices.size() == 45);
    REQUIRE(sphere.indices.size() == 144);
    checkCommon(sphere);

    for (const Vertex& v : sphere.vertices) {
        REQUIRE(glm::length(v.position) == Approx(radius).margin(kEps));
        REQUIRE(glm::dot(v.normal, v.position) > 0.0f);
        REQUIRE(glm::length(v.normal - v.position / radius) < kEps);
    }
    // The first row is the north pole, the last the south pole.
    REQUIRE(sphere.vertices.front().position.y == Approx(radius));
    REQUIRE(sphere.vertices.back().position.y == Approx(-radius));
    // Row 2 of 4 is the equator (phi = pi/2); column 0 is at +x:
    // index = 2 * (8+1) + 0 = 18 -> (1.5, 0, 0).
    REQUIRE(sphere.vertices[18].position.x == Approx(radius));
    REQUIRE(sphere.vertices[18].position.y == Approx(0.0f).margin(kEps));

    // Minimal sphere: 3 slices, 2 stacks -> 4*3 = 12 vertices, 6*3*1 = 18 indices.
    const MeshData tiny = water::makeUvSphere(1.0f, 3, 2);
    REQUIRE(tiny.vertices.size() == 12);
    REQUIRE(tiny.indices.size() == 18);
    checkCommon(tiny);
}

TEST_CASE("makeTorus counts, tube distance and winding", "[mesh]") {
    // 8 x 6 segments: (8+1)*(6+1) = 63 vertices, 8*6*6 = 288 indices.
    const float major = 2.0f;
    const float minor = 0.5f;
    const MeshData torus = water::makeTorus(major, minor, 8, 6);
    REQUIRE(torus.vertices.size() == 63);
    REQUIRE(torus.indices.size() == 288);
    checkCommon(torus);

    for (const Vertex& v : torus.vertices) {
        // Nearest point on the tube centre circle (radius 2 in the XZ plane).
        const glm::vec2 xz(v.position.x, v.position.z);
        REQUIRE(glm::length(xz) > 0.0f);
        const glm::vec2 circleXz = major * glm::normalize(xz);
        const glm::vec3 tubeCentre(circleXz.x, 0.0f, circleXz.y);
        const glm::vec3 offset = v.position - tubeCentre;
        REQUIRE(glm::length(offset) == Approx(minor).margin(kEps));
        REQUIRE(glm::dot(v.normal, offset) > 0.0f);  // outward from the tube centre
        REQUIRE(glm::length(v.normal - offset / minor) < kEps);
    }
    // Vertex 0: theta = 0, phi = 0 -> outer equator on +x: (2 + 0.5, 0, 0).
    REQUIRE(torus.vertices[0].position.x == Approx(2.5f));
    REQUIRE(torus.vertices[0].position.y == Approx(0.0f).margin(kEps));
}

TEST_CASE("mesh generators reject invalid arguments", "[mesh]") {
    REQUIRE_THROWS_AS(water::makeGrid(0.0f, 1.0f, 1, 1), std::invalid_argument);
    REQUIRE_THROWS_AS(water::makeGrid(1.0f, -1.0f, 1, 1), std::invalid_argument);
    REQUIRE_THROWS_AS(water::makeGrid(1.0f, 1.0f, 0, 1), std::invalid_argument);
    REQUIRE_THROWS_AS(water::makeGrid(1.0f, 1.0f, 1, 0), std::invalid_argument);
    REQUIRE_THROWS_AS(water::makeGrid(std::nanf(""), 1.0f, 1, 1), std::invalid_argument);
    REQUIRE_THROWS_AS(water::makeCube(0.0f), std::invalid_argument);
    REQUIRE_THROWS_AS(water::makeCube(-2.0f), std::invalid_argument);
    REQUIRE_THROWS_AS(water::makeUvSphere(0.0f, 8, 4), std::invalid_argument);
    REQUIRE_THROWS_AS(water::makeUvSphere(1.0f, 2, 4), std::invalid_argument);
    REQUIRE_THROWS_AS(water::makeUvSphere(1.0f, 8, 1), std::invalid_argument);
    REQUIRE_THROWS_AS(water::makeTorus(0.0f, 0.5f, 8, 6), std::invalid_argument);
    REQUIRE_THROWS_AS(water::makeTorus(2.0f, 0.0f, 8, 6), std::invalid_argument);
    REQUIRE_THROWS_AS(water::makeTorus(1.0f, 1.0f, 8, 6), std::invalid_argument);
    REQUIRE_THROWS_AS(water::makeTorus(2.0f, 0.5f, 2, 6), std::invalid_argument);
    REQUIRE_THROWS_AS(water::makeTorus(2.0f, 0.5f, 8, 2), std::invalid_argument);
}

TEST_CASE("makeGridAt cuts the quad where it is told, with makeGrid's layout", "[mesh]") {
    // A 10 x 2 quad cut at u = 0.1 and 0.9: columns 1, 8 and 1 wide.
    const MeshData cut = water::makeGridAt(10.0f, 2.0f, {0.1f, 0.9f});
    REQUIRE(cut.vertices.size() == 8);
    REQUIRE(cut.indices.size() == 18);
    checkCommon(cut);
    CHECK(cut.vertices[1].position.x == Approx(-4.0f));
    CHECK(cut.vertices[2].position.x == Approx(4.0f));
    for (const Vertex& v : cut.vertices) {
        CHECK(v.uv.x == Approx((v.position.x + 5.0f) / 10.0f).margin(kEps));
        CHECK(v.uv.y == Approx((v.position.z + 1.0f) / 2.0f).margin(kEps));
    }
    for (std::size_t t = 0; t < cut.indices.size(); t += 3) {
        const glm::vec3 a = cut.vertices[cut.indices[t]].position;
        const glm::vec3 b = cut.vertices[cut.indices[t + 1]].position;
        const glm::vec3 c = cut.vertices[cut.indices[t + 2]].position;
        REQUIRE(glm::cross(b - a, c - a).y > 0.0f);
    }
    // No cut is the single quad of makeGrid, vertex for vertex.
    const MeshData plain = water::makeGridAt(3.0f, 4.0f, {});
    const MeshData grid = water::makeGrid(3.0f, 4.0f, 1, 1);
    REQUIRE(plain.vertices.size() == grid.vertices.size());
    for (std::size_t i = 0; i < grid.vertices.size(); ++i) {
        CHECK(plain.vertices[i].position == grid.vertices[i].position);
        CHECK(plain.vertices[i].uv == grid.vertices[i].uv);
    }
    CHECK(plain.indices == grid.indices);
    CHECK_THROWS_AS(water::makeGridAt(1.0f, 1.0f, {0.5f, 0.5f}), std::invalid_argument);
    CHECK_THROWS_AS(water::makeGridAt(1.0f, 1.0f, {0.0f}), std::invalid_argument);
    CHECK_THROWS_AS(water::makeGridAt(1.0f, 1.0f, {1.0f}), std::invalid_argument);
    CHECK_THROWS_AS(water::makeGridAt(0.0f, 1.0f, {}), std::invalid_argument);
}
