// The 3D noise volume in its four stages, as docs/03_noise.md defines them:
//
//   random      r[x,y,z] in [0,1): std::mt19937 gen(seed), values drawn with
//               x fastest, then y, then z; each value is (gen() >> 8) / 2^24.
//   block       b_s(x,y,z) = r[x/s, y/s, z/s]                  (integer division)
//   smooth      trilinear interpolation of the level lattice r restricted to
//               [0,W/s) x [0,H/s) x [0,D/s). Per axis, with i = x/s and
//               frac = x/s - floor(x/s):
//                   value = frac * r[i] + (1 - frac) * r[i-1],
//               where i-1 wraps to N/s - 1 when i = 0, so every level tiles
//               seamlessly across the volume boundary.
//   turbulence  T(p) = sum over s = Z, Z/2, ..., 1 of smooth_s(p) * s, divided
//               by 2Z. The result lies in [0,1).
//
// Sizes are powers of two in 16..256 (each axis independently); the zoom is a
// power of two with 1 <= zoom <= min(W, H, D).
//
// This file is the definition, written to be read. The chapter makes its volume with the fast
// generator (fast_noise.hpp), which gives the same values without storing the random stage
// whole; tests/unit/test_fast_noise.cpp proves the two equal.
#pragma once

#include <cassert>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace water {

constexpr std::uint32_t kDefaultNoiseSeed = 42;
constexpr int kDefaultNoiseZoom = 32;
constexpr int kMinNoiseSize = 16;
constexpr int kMaxNoiseSize = 256;

struct NoiseSize {
    int width = 256, height = 256, depth = 256;
};

// One channel of floats, x fastest, then y, then z.
struct NoiseVolume {
    int width = 0, height = 0, depth = 0;
    std::vector<float> values;

    std::size_t index(int x, int y, int z) const {
        assert(x >= 0 && x < width && y >= 0 && y < height && z >= 0 && z < depth);
        return static_cast<std::size_t>(x) +
               static_cast<std::size_t>(width) *
                   (static_cast<std::size_t>(y) +
                    static_cast<std::size_t>(height) * static_cast<std::size_t>(z));
    }
    // Unchecked in release builds (asserts in debug builds).
    float at(int x, int y, int z) const { return values[index(x, y, z)]; }
    float& at(int x, int y, int z) { return values[index(x, y, z)]; }
    NoiseSize size() const { return NoiseSize{width, height, depth}; }
};

// Validation. All throw std::invalid_argument with a message naming the bad value.
void checkNoiseSize(NoiseSize size);
void checkNoiseZoom(NoiseSize size, int zoom);
void checkNoiseSlice(NoiseSize size, int z);
// Checks the volume's size and that values.size() == width * height * depth.
void checkNoiseVolume(const NoiseVolume& volume);

// Values in one z slice (width * height) and in the whole volume.
std::size_t sliceTexels(NoiseSize size);
std::size_t volumeTexels(NoiseSize size);

// Stage 1: the random lattice. Each value is a 24-bit integer divided by 2^24: exact in float.
inline float unitFromBits(std::uint32_t bits) {
    return static_cast<float>(bits >> 8) * (1.0f / 16777216.0f);
}
NoiseVolume randomVolume(NoiseSize size, std::uint32_t seed = kDefaultNoiseSeed);

// Where texel p of a level with zoom s reads the lattice along one axis of n texels: index
// i = p/s with weight frac = (p mod s)/s, and its neighbour i-1 (wrapped to n/s - 1) with
// weight 1 - frac. frac is exact in float, since s is a power of two.
struct AxisTap {
    int i, iPrev;
    float frac;
};
AxisTap axisTap(int p, int s, int n);

// Stages 2 and 3 in z slice z (width * height values, x fastest), from the lattice planes they
// read (rows of `width` values): block reads plane z/s; smooth reads plane k = z/s and its
// wrapped neighbour k-1. Only rows y < H/s of a plane are read.
std::vector<float> blockSlice(NoiseSize size, int zoom, const float* plane);
std::vector<float> smoothSlice(NoiseSize size, int zoom, int z, const float* plane,
                               const float* previousPlane);
// The same from a stored random volume. Throw std::invalid_argument on a bad zoom or slice.
std::vector<float> blockSlice(const NoiseVolume& random, int zoom, int z);
std::vector<float> smoothSlice(const NoiseVolume& random, int zoom, int z);

// Stage 4 in z slice z: every smooth level's slice, weighted by its zoom, summed, over 2Z.
std::vector<float> turbulenceSlice(const NoiseVolume& random, int zoom, int z);

// Whole volumes of stages 2 and 3, slice by slice.
NoiseVolume blockVolume(const NoiseVolume& random, int zoom);
NoiseVolume smoothVolume(const NoiseVolume& random, int zoom);

}  // namespace water
