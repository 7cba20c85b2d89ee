// Procedural mesh generation on the CPU.
//
// Every generator returns an indexed triangle list. Front faces are wound
// counter-clockwise when seen from outside the surface (OpenGL's default
// glFrontFace(GL_CCW)), and the vertex normals are unit length and point
// outward, so back-face culling and lighting work without extra set-up.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

namespace water {

struct Vertex {
    glm::vec3 position;
    glm::vec3 normal;
    glm::vec2 uv;
};

// Triangle list: indices.size() is a multiple of 3, each triple is one
// triangle, counter-clockwise front faces seen from outside.
struct MeshData {
    std::vector<Vertex> vertices;
    std::vector<std::uint32_t> indices;
};

// Flat grid in the XZ plane at y = 0, centred on the origin, normal +Y.
// (cellsX + 1) * (cellsZ + 1) vertices, 6 * cellsX * cellsZ indices.
// uv runs 0..1 across the grid: u along +x, v along +z. Front face seen from +Y.
// Throws std::invalid_argument unless sizes > 0 and cell counts >= 1.
MeshData makeGrid(float sizeX, float sizeZ, int cellsX, int cellsZ);

// The same quad as makeGrid(sizeX, sizeZ, 1, 1), cut across at each u in `cutsU` (rising,
// strictly between 0 and 1): one row of columns with their edges where those cuts are, the uv
// as makeGrid's. For a quad that another one meets in the middle of an edge (the pool's deck):
// a vertex there, so that the two share the edge's ends and no pixel falls between them (a
// "T-junction" leaves such cracks). Throws std::invalid_argument unless sizes > 0 and the cuts
// are as said.
MeshData makeGridAt(float sizeX, float sizeZ, const std::vector<float>& cutsU);

// Axis-aligned cube with edge length `size`, centred on the origin.
// 24 vertices (4 per face, so each face has its own normal), 36 indices,
// uv 0..1 on every face (v = 1 at the face's "up" edge).
// Throws std::invalid_argument unless size > 0.
MeshData makeCube(float size);

// UV sphere centred on the origin. `slices` segments around the Y axis,
// `stacks` bands from the north pole (+Y) to the south pole (-Y).
// The seam column and the pole rows are duplicated so uv is continuous:
// (slices + 1) * (stacks + 1) vertices, 6 * slices * (stacks - 1) indices
// (the degenerate triangles at the poles are omitted).
// u = longitude / 2pi, v = 1 at the north pole, 0 at the south pole.
// Throws std::invalid_argument unless radius > 0, slices >= 3, stacks >= 2.
MeshData makeUvSphere(float radius, int slices, int stacks);

// Torus around the Y axis, centred on the origin. The tube centre circle has
// radius `majorRadius` in the XZ plane, the tube radius is `minorRadius`.
// (majorSegments + 1) * (minorSegments + 1) vertices (seams duplicated),
// 6 * majorSegments * minorSegments indices. u follows the major angle,
// v the minor angle (v = 0 on the outer equator, going up over the top first).
// Throws std::invalid_argument unless 0 < minorRadius < majorRadius and
// both segment counts >= 3.
MeshData makeTorus(float majorRadius, float minorRadius, int majorSegments, int minorSegments);

}  // namespace water
