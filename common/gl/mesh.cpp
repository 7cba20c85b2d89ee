#include "common/gl/mesh.hpp"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace water {

Mesh::Mesh(const MeshData& data)
    : vao_(makeVertexArray()),
      vertices_(makeBuffer()),
      indices_(makeBuffer()),
      indexCount_(static_cast<GLsizei>(data.indices.size())) {
    glBindVertexArray(vao_.id());
    glBindBuffer(GL_ARRAY_BUFFER, vertices_.id());
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(data.vertices.size() * sizeof(Vertex)),
                 data.vertices.data(), GL_STATIC_DRAW);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, indices_.id());
    glBufferData(GL_ELEMENT_ARRAY_BUFFER,
                 static_cast<GLsizeiptr>(data.indices.size() * sizeof(std::uint32_t)),
                 data.indices.data(), GL_STATIC_DRAW);
    const auto stride = static_cast<GLsizei>(sizeof(Vertex));
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride,
                          reinterpret_cast<const void*>(offsetof(Vertex, position)));
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, stride,
                          reinterpret_cast<const void*>(offsetof(Vertex, normal)));
    glEnableVertexAttribArray(2);
    glVertexAttribPointer(2, 2, GL_FLOAT, GL_FALSE, stride,
                          reinterpret_cast<const void*>(offsetof(Vertex, uv)));
    glBindVertexArray(0);
#ifdef __EMSCRIPTEN__
    std::vector<std::uint32_t> edges;
    edges.reserve(data.indices.size() * 2);
    for (std::size_t i = 0; i + 2 < data.indices.size(); i += 3) {
        const std::uint32_t a = data.indices[i], b = data.indices[i + 1], c = data.indices[i + 2];
        edges.insert(edges.end(), {a, b, b, c, c, a});
    }
    edges_ = makeBuffer();
    edgeIndexCount_ = static_cast<GLsizei>(edges.size());
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, edges_.id());
    glBufferData(GL_ELEMENT_ARRAY_BUFFER,
                 static_cast<GLsizeiptr>(edges.size() * sizeof(std::uint32_t)), edges.data(),
                 GL_STATIC_DRAW);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
#endif
}

void Mesh::draw() const {
    glBindVertexArray(vao_.id());
    glDrawElements(GL_TRIANGLES, indexCount_, GL_UNSIGNED_INT, nullptr);
}

void Mesh::drawEdges() const {
    glBindVertexArray(vao_.id());
#ifdef __EMSCRIPTEN__
    glDepthRangef(0.0f, 1.0f - 1.0f / 65536.0f);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, edges_.id());
    glDrawElements(GL_LINES, edgeIndexCount_, GL_UNSIGNED_INT, nullptr);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, indices_.id());  // the vertex array's own again
    glDepthRangef(0.0f, 1.0f);
#else
    glEnable(GL_POLYGON_OFFSET_LINE);
    glPolygonOffset(-1.0f, -1.0f);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glDrawElements(GL_TRIANGLES, indexCount_, GL_UNSIGNED_INT, nullptr);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glDisable(GL_POLYGON_OFFSET_LINE);
#endif
}

FullscreenTriangle::FullscreenTriangle() : vao_(makeVertexArray()) {}

void FullscreenTriangle::draw() const {
    glBindVertexArray(vao_.id());
    glDrawArrays(GL_TRIANGLES, 0, 3);
}

}  // namespace water
