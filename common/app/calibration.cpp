#include "common/app/calibration.hpp"

#include "common/gl/gpu_timer.hpp"

#include <chrono>
#include <cstdint>
#include <vector>

namespace water {
namespace {

// Texels that differ from their neighbours (a hashed pattern), so the fetch reads real data.
Texture makeCalibrationTexture(int width, int height) {
    std::vector<std::uint8_t> texels(static_cast<std::size_t>(width) *
                                     static_cast<std::size_t>(height) * 4);
    std::uint32_t state = 2463534242u;  // xorshift32: the same texture in every run
    for (std::uint8_t& texel : texels) {
        state ^= state << 13;
        state ^= state >> 17;
        state ^= state << 5;
        texel = static_cast<std::uint8_t>(state >> 24);
    }
    Texture texture = makeTexture2D(width, height, 4, texels.data(), GL_UNSIGNED_BYTE);
    texture.setSampling(GL_LINEAR, GL_CLAMP_TO_EDGE);
    return texture;
}

}  // namespace

CalibrationPass::CalibrationPass(ShaderLibrary& shaders, int width, int height)
    : program_(&shaders.load("common/fullscreen.vert", "common/calibration.frag")),
      texture_(makeCalibrationTexture(width, height)),
      target_(GL_RGBA8) {
    target_.resize(width, height);
}

double CalibrationPass::measure() const {
    finishGpu();
    const auto start = std::chrono::steady_clock::now();
    target_.bind();
    glDisable(GL_DEPTH_TEST);
    program_->use();
    texture_.bind(0);
    program_->set("surfaceTexture", 0);
    triangle_.draw();
    glEnable(GL_DEPTH_TEST);
    finishGpu();
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
        .count();
}

}  // namespace water
