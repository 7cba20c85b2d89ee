// Reading a frame back from the GPU, for screenshots.
#pragma once

#include "common/core/image.hpp"
#include "common/gl/gl.hpp"

namespace water {

// The colour of `target` (0: the window's back buffer) as an opaque RGBA image, top row first.
Image readTarget(GLuint target, int width, int height);

}  // namespace water
