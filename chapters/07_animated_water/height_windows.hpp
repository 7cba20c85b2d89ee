// What the CPU keeps of a height volume that lives on the GPU: the texels under a few small
// windows of the surface (the floating objects' footprints), for every time slice, exactly as
// the texture holds them (half floats), sampled as GL_LINEAR with GL_REPEAT samples it
// (chapters/03_noise/volume_sampler.hpp). A whole 256^3 copy would take 32 MiB more than a chapter
// may use; the windows of chapter 07's three objects take about 2 (30 x 31, 30 x 30 and
// 42 x 42 texels by 256 slices of halves: 1.75 MiB).
//
//   HeightWindows windows(size, {windowAround(size, poolWidth, tiles, {centre, radius}), ...});
//   texture.build(lattice, zoom, [&](int z, float* slice) { mix(z, slice); windows.take(z, slice);
//   }); windows.sample({s, t, r});   // what the shader's texture() returns there
#pragma once

#include "chapters/03_noise/noise.hpp"
#include "chapters/07_animated_water/floating.hpp"

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <cstdint>
#include <vector>

namespace water {

// Texels [x, x + width) x [y, y + height) of every slice (x and y may be any integers: they
// wrap modulo the volume's size, as GL_REPEAT does).
struct TexelRect {
    int x = 0, y = 0, width = 0, height = 0;
};

// A disc of the pool's surface: centre (pool x, z) and radius, in metres.
struct PoolDisc {
    glm::vec2 centre{0.0f};
    float radius = 0.0f;
};

// The texels a sample anywhere in `disc` can read, where the volume repeats `tiles` times
// across a pool `poolWidth` wide: the shaders' texture coordinate of pool x is
// s = (x/poolWidth + 0.5) * tiles, texel i's centre lies at s = (i + 0.5)/W; one texel more on
// each side for the linear filter. Never wider than the volume (that much covers every texel).
TexelRect windowAround(NoiseSize size, float poolWidth, float tiles, PoolDisc disc);

// How far from its centre (in x, z) a floating hull reads the water, however it tilts: each
// column is read at its bottom, half the hull's height below the centre, so at most
// sqrt(offset^2 + (height/2)^2) away (chapters/07_animated_water/floating.cpp; the hull never moves
// sideways).
float hullReadRadius(const Hull& hull);

class HeightWindows {
  public:
    HeightWindows() = default;
    // Throws std::invalid_argument for a window wider than the volume or empty.
    HeightWindows(NoiseSize size, std::vector<TexelRect> windows);

    // Copies the windows' texels of slice z (W x H floats, x fastest) as the texture will hold
    // them: as half floats. Different z may be taken on different threads at once.
    void take(int z, const float* slice);

    // The value at texture coordinate (s, t, r) = str, as GL_LINEAR + GL_REPEAT gives it.
    // Throws std::out_of_range when a texel it needs lies in no window.
    float sample(glm::vec3 str) const;

    NoiseSize size() const { return size_; }
    // The memory the windows' texels take.
    std::size_t bytes() const;

  private:
    struct Window {
        TexelRect rect;
        std::vector<std::uint16_t> halves;  // width * height per slice, x fastest, then y, then z
    };
    float texel(int i, int j, int k) const;
    NoiseSize size_{0, 0, 0};
    std::vector<Window> windows_;
};

}  // namespace water
