#include "common/core/mesh_data.hpp"

#include <cmath>
#include <cstddef>
#include <limits>
#include <stdexcept>
#include <string>

namespace water {

namespace {

constexpr float kPi = 3.14159265358979323846f;

void requirePositive(float value, const char* what) {
    // Written as !(value > 0) so that NaN is rejected too.
    if (!(value > 0.0f) || !std::isfinite(value)) {
        throw std::invalid_argument(std::string(what) + " must be positive and finite");
    }
}

void requireAtLeast(int value, int minimum, const char* what) {
    if (value < minimum) {
        throw std::invalid_argument(std::string(what) + " must be at least " +
                                    std::to_string(minimum));
    }
}

// Number of vertices of a (columns + 1) x (rows + 1) lattice, checked so that
// every vertex can be addressed by a 32-bit index.
std::size_t latticeVertexCount(int columns, int rows) {
    const std::size_t count =
        (static_cast<std::size_t>(columns) + 1) * (static_cast<std::size_t>(rows) + 1);
    if (count > std::numeric_limits<std::uint32_t>::max()) {
        throw std::invalid_argument("too many vertices for 32-bit indices");
    }
    return count;
}

// Index of lattice vertex (column i, row j) with `columns + 1` vertices per row.
std::uint32_t latticeIndex(int i, int j, int columns) {
    return static_cast<std::uint32_t>(j) * (static_cast<std::uint32_t>(columns) + 1u) +
           static_cast<std::uint32_t>(i);
}

void pushTriangle(MeshData& mesh, std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    mesh.indices.push_back(a);
    mesh.indices.push_back(b);
    mesh.indices.push_back(c);
}

float fraction(int i, int n) {
    return static_cast<float>(i) / static_cast<float>(n);
}

// The grid of makeGrid with its lines at the given fractions of each side (0 first, 1 last).
MeshData makeLattice(float sizeX, float sizeZ, const std::vector<float>& us,
                     const std::vector<float>& vs) {
    const int cellsX = static_cast<int>(us.size()) - 1;
    const int cellsZ = static_cast<int>(vs.size()) - 1;
    MeshData mesh;
    mesh.vertices.reserve(latticeVertexCount(cellsX, cellsZ));
    mesh.indices.reserve(6 * static_cast<std::size_t>(cellsX) * static_cast<std::size_t>(cellsZ));

    for (const float v : vs) {
        for (const float u : us) {
            Vertex vertex;
            vertex.position = glm::vec3((u - 0.5f) * sizeX, 0.0f, (v - 0.5f) * sizeZ);
            vertex.normal = glm::vec3(0.0f, 1.0f, 0.0f);
            vertex.uv = glm::vec2(u, v);
            mesh.vertices.push_back(vertex);
        }
    }

    // Seen from +Y (looking down, +x to the right, +z towards the viewer's
    // bottom edge), the order (x0,z0) -> (x0,z1) -> (x1,z0) is counter-clockwise:
    // (0,0,dz) x (dx,0,0) = (0, dz*dx, 0), which points up.
    for (int j = 0; j < cellsZ; ++j) {
        for (int i = 0; i < cellsX; ++i) {
            const std::uint32_t v00 = latticeIndex(i, j, cellsX);
            const std::uint32_t v10 = latticeIndex(i + 1, j, cellsX);
            const std::uint32_t v01 = latticeIndex(i, j + 1, cellsX);
            const std::uint32_t v11 = latticeIndex(i + 1, j + 1, cellsX);
            pushTriangle(mesh, v00, v01, v10);
            pushTriangle(mesh, v10, v01, v11);
        }
    }
    return mesh;
}

std::vector<float> evenFractions(int cells) {
    std::vector<float> fractions;
    for (int i = 0; i <= cells; ++i) {
        fractions.push_back(fraction(i, cells));
    }
    return fractions;
}

}  // namespace

MeshData makeGrid(float sizeX, float sizeZ, int cellsX, int cellsZ) {
    requirePositive(sizeX, "grid sizeX");
    requirePositive(sizeZ, "grid sizeZ");
    requireAtLeast(cellsX, 1, "grid cellsX");
    requireAtLeast(cellsZ, 1, "grid cellsZ");
    latticeVertexCount(cellsX, cellsZ);  // checked before the lists are made
    return makeLattice(sizeX, sizeZ, evenFractions(cellsX), evenFractions(cellsZ));
}

MeshData makeGridAt(float sizeX, float sizeZ, const std::vector<float>& cutsU) {
    requirePositive(sizeX, "grid sizeX");
    requirePositive(sizeZ, "grid sizeZ");
    std::vector<float> us{0.0f};
    for (const float u : cutsU) {
        if (!(u > us.back() && u < 1.0f)) {
            throw std::invalid_argument("makeGridAt: cuts must rise strictly inside (0, 1)");
        }
        us.push_back(u);
    }
    us.push_back(1.0f);
    return makeLattice(sizeX, sizeZ, us, {0.0f, 1.0f});
}

MeshData makeCube(float size) {
    requirePositive(size, "cube size");
    const float h = 0.5f * size;

    // For every face: outward normal n and in-face axes (right, up) with
    // cross(right, up) == n, so the corner order (0,0),(1,0),(1,1),(0,1)
    // is counter-clockwise seen from outside.
    struct Face {
        glm::vec3 normal;
        glm::vec3 right;
        glm::vec3 up;
    };
    const Face faces[6] = {
        {{1, 0, 0}, {0, 0, -1}, {0, 1, 0}},   // +X
        {{-1, 0, 0}, {0, 0, 1}, {0, 1, 0}},   // -X
        {{0, 1, 0}, {1, 0, 0}, {0, 0, -1}},   // +Y
        {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}},   // -Y
        {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}},    // +Z
        {{0, 0, -1}, {-1, 0, 0}, {0, 1, 0}},  // -Z
    };
    const glm::vec2 corners[4] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};

    MeshData mesh;
    mesh.vertices.reserve(24);
    mesh.indices.reserve(36);
    for (const Face& face : faces) {
        const auto base = static_cast<std::uint32_t>(mesh.vertices.size());
        for (const glm::vec2& uv : corners) {
            Vertex vertex;
            vertex.position = h * (face.normal + (2.0f * uv.x - 1.0f) * face.right +
                                   (2.0f * uv.y - 1.0f) * face.up);
            vertex.normal = face.normal;
            vertex.uv = uv;
            mesh.vertices.push_back(vertex);
        }
        pushTriangle(mesh, base, base + 1, base + 2);
        pushTriangle(mesh, base, base + 2, base + 3);
    }
    return mesh;
}

MeshData makeUvSphere(float radius, int slices, int stacks) {
    requirePositive(radius, "sphere radius");
    requireAtLeast(slices, 3, "sphere slices");
    requireAtLeast(stacks, 2, "sphere stacks");

    MeshData mesh;
    mesh.vertices.reserve(latticeVertexCount(slices, stacks));
    mesh.indices.reserve(6 * static_cast<std::size_t>(slices) *
                         (static_cast<std::size_t>(stacks) - 1));

    // Row j is at polar angle phi = pi * j / stacks measured from +Y; column i
    // is at longitude theta = 2pi * i / slices, increasing counter-clockwise
    // seen from above (+x towards -z).
    for (int j = 0; j <= stacks; ++j) {
        const float phi = kPi * fraction(j, stacks);
        float sinPhi = std::sin(phi);
        float cosPhi = std::cos(phi);
        if (j == 0 || j == stacks) {
            // Make the poles exact instead of relying on sin(pi) ~ 0.
            sinPhi = 0.0f;
            cosPhi = (j == 0) ? 1.0f : -1.0f;
        }
        for (int i = 0; i <= slices; ++i) {
            const float u = fraction(i, slices);
            const float theta = 2.0f * kPi * u;
            const glm::vec3 direction(sinPhi * std::cos(theta), cosPhi, -sinPhi * std::sin(theta));
            Vertex vertex;
            vertex.normal = glm::normalize(direction);
            vertex.position = radius * vertex.normal;
            vertex.uv = glm::vec2(u, 1.0f - fraction(j, stacks));
            mesh.vertices.push_back(vertex);
        }
    }

    // Seen from outside with north up, column i + 1 lies to the right of
    // column i and row j + 1 lies below row j. For the quad
    //   a = (i, j)     b = (i+1, j)
    //   c = (i, j+1)   d = (i+1, j+1)
    // a -> c -> d and a -> d -> b are counter-clockwise. In the first row a and b
    // coincide (north pole) and in the last row c and d do (south pole), so
    // the triangle that would be degenerate there is skipped.
    for (int j = 0; j < stacks; ++j) {
        for (int i = 0; i < slices; ++i) {
            const std::uint32_t a = latticeIndex(i, j, slices);
            const std::uint32_t b = latticeIndex(i + 1, j, slices);
            const std::uint32_t c = latticeIndex(i, j + 1, slices);
            const std::uint32_t d = latticeIndex(i + 1, j + 1, slices);
            if (j != stacks - 1) {
                pushTriangle(mesh, a, c, d);
            }
            if (j != 0) {
                pushTriangle(mesh, a, d, b);
            }
        }
    }
    return mesh;
}

MeshData makeTorus(float majorRadius, float minorRadius, int majorSegments, int minorSegments) {
    requirePositive(majorRadius, "torus majorRadius");
    requirePositive(minorRadius, "torus minorRadius");
    if (!(minorRadius < majorRadius)) {
        throw std::invalid_argument("torus minorRadius must be smaller than majorRadius");
    }
    requireAtLeast(majorSegments, 3, "torus majorSegments");
    requireAtLeast(minorSegments, 3, "torus minorSegments");

    MeshData mesh;
    mesh.vertices.reserve(latticeVertexCount(majorSegments, minorSegments));
    mesh.indices.reserve(6 * static_cast<std::size_t>(majorSegments) *
                         static_cast<std::size_t>(minorSegments));

    // Column i: major angle theta around Y (counter-clockwise seen from above).
    // Row j: minor angle phi around the tube, 0 on the outer equator and
    // increasing towards +Y first.
    for (int j = 0; j <= minorSegments; ++j) {
        const float v = fraction(j, minorSegments);
        const float phi = 2.0f * kPi * v;
        for (int i = 0; i <= majorSegments; ++i) {
            const float u = fraction(i, majorSegments);
            const float theta = 2.0f * kPi * u;
            const glm::vec3 radial(std::cos(theta), 0.0f, -std::sin(theta));
            const glm::vec3 tubeCentre = majorRadius * radial;
            Vertex vertex;
            vertex.normal =
                glm::normalize(std::cos(phi) * radial + std::sin(phi) * glm::vec3(0, 1, 0));
            vertex.position = tubeCentre + minorRadius * vertex.normal;
            vertex.uv = glm::vec2(u, v);
            mesh.vertices.push_back(vertex);
        }
    }

    // On the outer equator, seen from outside, column i + 1 is to the right
    // and row j + 1 is above. For the quad
    //   c = (i, j+1)   d = (i+1, j+1)
    //   a = (i, j)     b = (i+1, j)
    // a -> b -> d and a -> d -> c are counter-clockwise.
    for (int j = 0; j < minorSegments; ++j) {
        for (int i = 0; i < majorSegments; ++i) {
            const std::uint32_t a = latticeIndex(i, j, majorSegments);
            const std::uint32_t b = latticeIndex(i + 1, j, majorSegments);
            const std::uint32_t c = latticeIndex(i, j + 1, majorSegments);
            const std::uint32_t d = latticeIndex(i + 1, j + 1, majorSegments);
            pushTriangle(mesh, a, b, d);
            pushTriangle(mesh, a, d, c);
        }
    }
    return mesh;
}

}  // namespace water
