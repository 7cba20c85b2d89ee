#include "common/gl/frame_limits.hpp"

#include "common/gl/gl.hpp"

namespace water {

DriverLimits queryDriverLimits() {
    DriverLimits limits;
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &limits.maxTextureSize);
    glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &limits.maxRenderbufferSize);
    GLint viewport[2] = {0, 0};
    glGetIntegerv(GL_MAX_VIEWPORT_DIMS, viewport);
    limits.maxViewportWidth = viewport[0];
    limits.maxViewportHeight = viewport[1];
    return limits;
}

std::string frameSizeRefusal(int width, int height, const DriverLimits& limits) {
    const std::string size = std::to_string(width) + "x" + std::to_string(height);
    const int side = width > height ? width : height;
    auto refuse = [&](const char* limit, int value) {
        return "this OpenGL driver cannot render a frame of " + size + ": its " + limit + " is " +
               std::to_string(value) + " (choose a smaller --size)";
    };
    if (side > limits.maxTextureSize) {
        return refuse("GL_MAX_TEXTURE_SIZE", limits.maxTextureSize);
    }
    if (side > limits.maxRenderbufferSize) {
        return refuse("GL_MAX_RENDERBUFFER_SIZE", limits.maxRenderbufferSize);
    }
    if (width > limits.maxViewportWidth) {
        return refuse("GL_MAX_VIEWPORT_DIMS width", limits.maxViewportWidth);
    }
    if (height > limits.maxViewportHeight) {
        return refuse("GL_MAX_VIEWPORT_DIMS height", limits.maxViewportHeight);
    }
    return {};
}

}  // namespace water
