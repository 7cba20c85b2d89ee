// A mesh on the GPU: vertex array, vertex and index buffers, drawn with one call.
// Attribute locations: 0 position, 1 normal, 2 texture coordinate.
#pragma once

#include "common/core/mesh_data.hpp"
#include "common/gl/gl_objects.hpp"

namespace water {

class Mesh {
  public:
    explicit Mesh(const MeshData& data);
    void draw() const;
    // The triangles' edges as lines, a little in front of the surface they lie on (a
    // wireframe): glPolygonMode and a polygon offset on the desktop. WebGL2 has neither: there
    // the edges are an index buffer of lines of their own, drawn with a depth range a little
    // nearer (by 2^-16 of the depth at the far plane).
    void drawEdges() const;

  private:
    VertexArray vao_;
    Buffer vertices_;
    Buffer indices_;
    GLsizei indexCount_ = 0;
#ifdef __EMSCRIPTEN__
    Buffer edges_;
    GLsizei edgeIndexCount_ = 0;
#endif
};

// One triangle that covers the screen; the vertex shader makes its corners from gl_VertexID
// (see shaders/common/fullscreen.vert).
class FullscreenTriangle {
  public:
    FullscreenTriangle();
    void draw() const;

  private:
    VertexArray vao_;
};

}  // namespace water
