// The CPU twin of sampling a 3D texture with GL_LINEAR filtering and GL_REPEAT wrapping, for
// code that must see a volume exactly as a shader does (the normals of chapter 05, the floating
// objects of chapter 07).
//
// Texture coordinate s maps to texel space as u = s*W - 0.5: texel i's centre is at
// s = (i + 0.5)/W, where the sample is that texel's value; between centres the value is
// interpolated linearly, per axis (trilinear), and the texel indices wrap modulo the size, so
// s and s + 1 give the same value and s = 0 lies halfway between texels W-1 and 0.
// (A GPU computes the weights with limited precision, e.g. 8 bits on llvmpipe: see the
// parity tests for how far apart the two are.) The noise textures hold half floats: a twin that
// must see exactly their values rounds through halfFromFloat first.
#pragma once

#include <glm/vec3.hpp>

#include "chapters/03_noise/half_float.hpp"
#include "chapters/03_noise/noise.hpp"

namespace water {

// One axis of GL_LINEAR + GL_REPEAT: the two texels either side of u = s*n - 0.5 (wrapped into
// [0, n)) and the weight of the upper one.
struct LinearTap {
    int lower, upper;
    float weight;
};
LinearTap linearTap(float s, int n);

// Trilinear GL_LINEAR + GL_REPEAT over a volume of `size` whose texel (i, j, k) is fetch(i, j, k):
// the one definition that sampleVolumeLinear and the floating objects' HeightWindows share.
template <typename Fetch>
float sampleLinear(NoiseSize size, glm::vec3 str, const Fetch& fetch) {
    const LinearTap x = linearTap(str.x, size.width);
    const LinearTap y = linearTap(str.y, size.height);
    const LinearTap z = linearTap(str.z, size.depth);
    auto lerp = [](float a, float b, float w) { return a + w * (b - a); };
    auto row = [&](int j, int k) {
        return lerp(fetch(x.lower, j, k), fetch(x.upper, j, k), x.weight);
    };
    auto plane = [&](int k) { return lerp(row(y.lower, k), row(y.upper, k), y.weight); };
    return lerp(plane(z.lower), plane(z.upper), z.weight);
}

// The volume at texture coordinate (s, t, r) = str. The volume must hold
// width*height*depth values, each size >= 1 (any size: not only the noise sizes).
float sampleVolumeLinear(const NoiseVolume& volume, glm::vec3 str);

}  // namespace water
