#include "common/app/readback.hpp"

#include <algorithm>
#include <cstdint>
#include <utility>
#include <vector>

namespace water {

Image readTarget(GLuint target, int width, int height) {
    Image image{width, height, 4, {}};
    image.pixels.resize(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, target);
    if (target == 0) {
        glReadBuffer(GL_BACK);
    }
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, image.pixels.data());
    // GL's rows start at the bottom, PNG's at the top; the image is opaque.
    const std::size_t row = static_cast<std::size_t>(width) * 4;
    std::vector<std::uint8_t> flipped(image.pixels.size());
    for (int y = 0; y < height; ++y) {
        std::copy_n(image.pixels.begin() + static_cast<std::ptrdiff_t>(row) * y, row,
                    flipped.begin() + static_cast<std::ptrdiff_t>(row) * (height - 1 - y));
    }
    for (std::size_t i = 3; i < flipped.size(); i += 4) {
        flipped[i] = 255;
    }
    image.pixels = std::move(flipped);
    return image;
}

}  // namespace water
