// Surface normals of a height field y = h(x, z) (chapter 05), in world space with y up.
//
// A surface y = h(x, z) has the (unnormalised) upward normal (-dh/dx, 1, -dh/dz): the
// estimates differ only in how they take the two slopes from samples of h a step apart.
//   threePoint (the course paper's): three points around (x, z), A = (x, z+ez), B = (x-ex, z-ez),
//       C = (x+ex, z-ez), on the surface; N = normalize(cross(A - B, C - B))
//       = normalize(-(hC - hB)/2ex, 1, -(hA - (hB + hC)/2)/2ez). The z slope is centred on the
//       point, the x slope is the central one a step behind it (at z - ez): first order.
//   forward: T = (ex, h(x+ex, z) - h, 0), B = (0, h(x, z+ez) - h, ez), N = normalize(cross(B, T))
//       = normalize(-(h(x+ex, z) - h)/ex, 1, -(h(x, z+ez) - h)/ez). First order too, and exactly
//       the central slope half a step further on (the x slope at x + ex/2, the z one at z + ez/2).
//   central: h at x +- ex and z +- ez, slopes (h(x+e) - h(x-e))/2e: second order, centred.
//   analytic: the exact derivative of a wave sum (waves.hpp), the reference for all three.
// The textbook's published code flips the sign of the z tilt; the tests show why that is wrong.
//
// The volume twins sample a height volume exactly as shaders/05_wave_normals/height_normals.glsl
// does (GL_LINEAR + GL_REPEAT, see volume_sampler.hpp).
#pragma once

#include <functional>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "chapters/03_noise/noise.hpp"
#include "chapters/04_sine_waves/waves.hpp"

namespace water {

// World height at world (x, z).
using HeightField = std::function<float(float x, float z)>;

// step = (ex, ez) in world units, both > 0 (or one number for both).
glm::vec3 threePointNormal(const HeightField& h, float x, float z, glm::vec2 step);
glm::vec3 threePointNormal(const HeightField& h, float x, float z, float step);
glm::vec3 forwardNormal(const HeightField& h, float x, float z, glm::vec2 step);
glm::vec3 forwardNormal(const HeightField& h, float x, float z, float step);
glm::vec3 centralNormal(const HeightField& h, float x, float z, glm::vec2 step);
glm::vec3 centralNormal(const HeightField& h, float x, float z, float step);

// The exact normal of the surface y = heightScale * waveSum(waves, scale*x, scale*z, t), world
// x, z in metres: per wave dW/du = A*p*(sin u + b)^(p-1)*cos u and du/dx = -omega*cos(theta)*scale,
// du/dz = -omega*sin(theta)*scale. For the volume's waves, heightScale is waveVolumeHeightScale.
glm::vec3 analyticWaveNormal(const std::vector<Wave>& waves, float x, float z, float t,
                             float heightScale, float scale);

// A height volume as the water shader reads it: world (x, z) in the pool maps to texture
// (s, t) = (x, z)/poolWidth + 0.5, the slice coordinate is r, and the world height is
// heightScale * (value - mean).
struct HeightVolume {
    const NoiseVolume* volume = nullptr;
    float poolWidth = 8.0f;
    float heightScale = 1.0f;
    float mean = 0.0f;
    float slice = 0.0f;  // r, texture coordinate along the volume's third axis (time)
};

float volumeHeight(const HeightVolume& field, float x, float z);
// One texel step along x and along z, in world units: stepTexels * poolWidth / (W, H).
glm::vec2 volumeWorldStep(const HeightVolume& field, float stepTexels);
// threePointNormal, forwardNormal and centralNormal of volumeHeight, the step in texels.
glm::vec3 volumeThreePointNormal(const HeightVolume& field, float x, float z, float stepTexels);
glm::vec3 volumeForwardNormal(const HeightVolume& field, float x, float z, float stepTexels);
glm::vec3 volumeCentralNormal(const HeightVolume& field, float x, float z, float stepTexels);

}  // namespace water
