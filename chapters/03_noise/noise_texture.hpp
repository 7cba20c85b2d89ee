// The noise volume on the GPU: a one-channel 3D texture that repeats on every axis and
// filters linearly, so a shader can sample it anywhere (and it tiles, like the volume).
//
// The texels are half floats (GL_R16F): a value in [0, 1) moves by at most 2^-12, about 16
// times less than one step of an 8-bit pixel, and the texture takes half the memory and half
// the upload of 32-bit floats (32 MiB instead of 64 for 256^3). Nothing is clamped or rounded
// to 8 bits on the way.
#pragma once

#include "chapters/03_noise/fast_noise.hpp"
#include "chapters/03_noise/half_float.hpp"
#include "common/gl/gl_objects.hpp"

#include <vector>

namespace water {

// The obvious way: a new texture from a stored volume.
Texture makeNoiseTexture(const NoiseVolume& volume);

// The noise texture of a chapter that rebuilds it: keeps its GL storage while the size stays
// the same, and can make the turbulence straight into it, with no float volume on the CPU.
// Needs a current GL context (keep it in a std::optional until setup).
class NoiseTexture {
  public:
    NoiseTexture();

    // The turbulence of `random` at `zoom`, made slab by slab on all threads while this thread
    // uploads the slabs already done (streamTurbulenceHalves): no volume of floats or halves on
    // the CPU. `finish`, if given, changes each slice of floats first, on the making threads.
    // Throws std::invalid_argument on a bad zoom, like fillTurbulence.
    void build(const RandomLattice& random, int zoom, const SliceFinish& finish = {});
    // A stored volume (any values), converted to halves slab by slab.
    void upload(const NoiseVolume& volume);

    NoiseSize size() const { return size_; }
    const Texture& texture() const { return texture_; }
    void bind(int unit) const { texture_.bind(unit); }

  private:
    // Makes the texture's storage `size` (new storage only when the size changes) and binds it.
    void prepare(NoiseSize size);

    Texture texture_;
    NoiseSize size_{0, 0, 0};
};

// A width x height slice of floats as a 2D GL_R32F texture (nearest filtering, so each
// lattice cell of a stage stays a sharp square).
Texture makeSliceTexture(int width, int height, const std::vector<float>& values);

}  // namespace water
