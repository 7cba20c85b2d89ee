// A depth map for shadows: a depth texture that a shader samples as a sampler2DShadow (the
// comparison with the point's own depth done by the texture unit, four neighbours filtered).
#pragma once

#include "common/gl/gl_objects.hpp"

namespace water {

class ShadowMap {
  public:
    explicit ShadowMap(int size);
    // Binds it as the target, sets the viewport and clears the depth.
    void bind() const;
    const Texture& depth() const { return depth_; }

  private:
    int size_;
    GlHandle<detail::deleteFramebuffer> fbo_;
    Texture depth_;
};

}  // namespace water
