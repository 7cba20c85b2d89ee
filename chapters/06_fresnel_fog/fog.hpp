// Fog and absorption: distance fog (linear, exp, exp2), the sky's fade into fog below a
// direction height, and Beer-Lambert absorption of light in water per colour channel.
// The C++ twin of shaders/06_fresnel_fog/fog.glsl (tested against it in
// tests/gl/test_parity_fog.cpp). Chapter 06 teaches it; chapter 07 attenuates the underwater
// sunlight with it.
//
// Every fog factor here is a visibility: 1 = no fog, 0 = all fog, so that
//   colour = mix(fogColour, colour, factor).
#pragma once

#include <glm/vec3.hpp>

namespace water {

// 1 up to `start`, 0 from `end` on, linear in between: clamp((end - d) / (end - start), 0, 1).
// With end <= start it is a step at `start` (1 before, 0 from there on).
float linearFog(float distance, float start, float end);

// exp(-density * d): the fraction of light that crosses a uniform fog of that density.
// exp(-0.1 * 10) = 0.3679.
float expFog(float distance, float density);

// exp(-(density * d)^2): clear near the camera for longer, then a faster fall-off.
// exp(-(0.1 * 10)^2) = 0.3679 as well; at d = 5, exp(-0.25) = 0.7788 against exp's 0.6065.
float exp2Fog(float distance, float density);

// The sky's visibility for a unit view direction with height directionY (its y component):
//   smoothstep(0, skyHeight, directionY)
// All fog at and below the horizon, clear sky from skyHeight up, a smooth (C1) blend in
// between: it hides the sky box's horizon seam and the bottom of the box. skyHeight is
// clamped to at least 1e-4 (so smoothstep's edges never meet).
float skyFog(float directionY, float skyHeight);

// Absorption coefficients of pure water in 1/m at 650, 550 and 450 nm, standing for the red,
// green and blue channels: 0.340, 0.0565 and 0.00922 (R. M. Pope and E. S. Fry, "Absorption
// spectrum (380-700 nm) of pure water. II. Integrating cavity measurements", Applied Optics
// 36(33), 8710-8723, 1997; tabulated at omlc.org/spectra/water/data/pope97.txt). Red is
// absorbed 37 times faster than blue, which is why deep clear water looks blue. Scattering
// and whatever is dissolved in a real pool add to these; a chapter may scale them up.
glm::vec3 clearWaterAbsorption();

// Beer-Lambert: the fraction of light left per channel after `distance` through a medium with
// absorption coefficients sigma (per unit of distance): exp(-sigma * d). 1 at d = 0.
glm::vec3 beerLambertTransmittance(glm::vec3 sigma, float distance);

}  // namespace water
