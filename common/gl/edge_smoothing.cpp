#include "common/gl/edge_smoothing.hpp"

#include <algorithm>

namespace water {
namespace {

// In the browser an sRGB picture encodes what the smoothing writes (there is no switch to turn
// that off): the shader writes linear light there.
#ifdef __EMSCRIPTEN__
constexpr const char* kTargetEncodes = "#define TARGET_ENCODES 1\n";
#else
constexpr const char* kTargetEncodes = "";
#endif

}  // namespace

EdgeSmoothing::EdgeSmoothing(ShaderLibrary& shaders)
    : findEdges_(&shaders.load("common/fullscreen.vert", "common/edge_smoothing.frag",
                               "#define FIND_EDGES 1\n")),
      smooth_(
          &shaders.load("common/fullscreen.vert", "common/edge_smoothing.frag", kTargetEncodes)),
#ifdef __EMSCRIPTEN__
      copy_(shaders),
#endif
      bytes_(GL_RGBA8) {
}

void EdgeSmoothing::apply(const Framebuffer& picture) {
    // A texture cannot be read where it is written: the passes read a copy. Its bytes are the
    // picture's encoded values as they are (an sRGB texture would be decoded as it is read).
    bytes_.resize(picture.width(), picture.height());
#ifdef __EMSCRIPTEN__
    copy_.draw(picture.color(), bytes_.id(), picture.width(), picture.height());
#else
    copyColorBytes(picture, bytes_);
#endif

    picture.bind();
    glDisable(GL_DEPTH_TEST);
    glEnable(GL_STENCIL_TEST);
    // Depth and stencil together: a fill, where the stencil alone is a read-modify-write of
    // every pixel's word. The depth is not needed any more.
    glClearStencil(0);
    glClear(GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    bytes_.color().bind(0);

    // 1: the edges' pixels get a stencil of 1, and no colour. The outermost pixels are left
    // out: their neighbours' fetches would fall outside.
    glEnable(GL_SCISSOR_TEST);
    glScissor(1, 1, std::max(picture.width() - 2, 0), std::max(picture.height() - 2, 0));
    glStencilFunc(GL_ALWAYS, 1, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    findEdges_->use();
    findEdges_->set("picture", 0);
    triangle_.draw();

    glDisable(GL_SCISSOR_TEST);

    // 2: only they are smoothed.
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glStencilFunc(GL_EQUAL, 1, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    smooth_->use();
    smooth_->set("picture", 0);
    triangle_.draw();

    glDisable(GL_STENCIL_TEST);
    glEnable(GL_DEPTH_TEST);
}

}  // namespace water
