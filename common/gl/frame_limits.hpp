// The largest frame the driver can render: its texture, renderbuffer and viewport limits. The
// command line caps --size on its own (common/core/cli.hpp); a driver may allow less.
#pragma once

#include <string>

namespace water {

struct DriverLimits {
    int maxTextureSize = 0;       // GL_MAX_TEXTURE_SIZE: a colour target's side
    int maxRenderbufferSize = 0;  // GL_MAX_RENDERBUFFER_SIZE: a depth buffer's side
    int maxViewportWidth = 0;     // GL_MAX_VIEWPORT_DIMS
    int maxViewportHeight = 0;
};

// The current context's limits.
DriverLimits queryDriverLimits();

// Why the driver cannot render a frame of width x height (one line naming the limit), or empty
// when it can.
std::string frameSizeRefusal(int width, int height, const DriverLimits& limits);

}  // namespace water
