// Sunlight under the water: the direction the sun's light travels after refracting through the
// surface, the fraction that gets in (1 - F), how much is left after the path through the water
// to a point at some depth (Beer-Lambert), and where on the surface the light that reaches a
// point came in. The C++ twin of shaders/07_animated_water/underwater_light.glsl (tested against it
// in tests/gl/test_parity_underwater_light.cpp). Chapter 07 lights the pool with it; chapter 08
// looks up its caustics where surfaceEntryPoint says.
//
// Conventions: toSun is the unit vector from the surface towards the sun (so the light travels
// along -toSun); normal is the unit surface normal pointing up, out of the water; directions
// below the surface point the way the light travels (down, y < 0).
//
// With waves the normal that matters for a shaded point is the one where its light came in,
// not the one straight above it: take the entry point with the flat normal first, then look up
// the wave normal there (one step of a fixed-point iteration is usually enough).
#pragma once

#include <glm/vec3.hpp>

namespace water {

// refract(-toSun, normal, 1 / iorWater). Light from the air never totally reflects, so this is
// a unit vector whenever the sun is above the surface; zero when it is behind it
// (dot(toSun, normal) <= 0).
// The sun at 45 degrees over a flat surface is bent to 32.04 degrees from the vertical
// (sin t = sin 45 / 1.333 = 0.5305).
glm::vec3 refractedSunDirection(glm::vec3 toSun, glm::vec3 normal, float iorWater);

// The fraction of the sunlight that enters: 1 - F with the exact Fresnel equations (from the
// air, where Schlick is within 0.06 of them, but the exact form costs only a few more
// operations). 1 - F0 = 0.9796 with the sun overhead; 0 when the sun is behind the surface.
float sunTransmittance(glm::vec3 toSun, glm::vec3 normal, float iorWater);

// The length of the light's path from the surface down to a point `depth` below it, along the
// refracted direction: depth / -direction.y (= depth / cos theta_t under a flat surface).
// -direction.y is kept at least 1e-4, so a horizontal or zero direction gives a long path,
// never a division by zero.
float waterPathLength(glm::vec3 refractedDirection, float depth);

// The surface point (at height surfaceHeight) that the refracted sun ray through `point` came
// from: S = P + (-r) (h - P.y) / (-r.y), for a flat surface. The same 1e-4 guard on -r.y.
glm::vec3 surfaceEntryPoint(glm::vec3 point, glm::vec3 refractedDirection, float surfaceHeight);

// How much wider the beam is across its direction after it bent: cos theta_t / cos theta_i,
// the cosines of the refracted and the incoming ray with the normal. The light that crosses an
// area A of the surface was a beam A cos theta_i wide and becomes one A cos theta_t wide, so its
// irradiance across the beam falls by this much (1 with the sun overhead; 0.8477 / 0.7071 = 1.199
// at 45 degrees). 0 when the sun is behind the surface.
float refractedBeamWidening(glm::vec3 toSun, glm::vec3 normal, float iorWater);

// The sunlight at a point `depth` below the surface, across the refracted beam, per channel, for
// unit sunlight across the sun's: sunTransmittance / refractedBeamWidening *
// exp(-sigma * waterPathLength(refracted, depth)), with sigma the water's absorption (e.g.
// clearWaterAbsorption() from fog.hpp). Times N.L with the refracted direction, this is what a
// surface there receives: on a floor under flat water, (1 - F) exp(-sigma L) cos theta_i, the
// dry floor's cos theta_i less what the surface reflects and the water absorbs, never more.
glm::vec3 underwaterSunLight(glm::vec3 toSun, glm::vec3 normal, float iorWater, float depth,
                             glm::vec3 sigma);
glm::vec3 underwaterSunLight(glm::vec3 toSun, glm::vec3 normal, float iorWater, float depth,
                             glm::vec3 sigma);

}  // namespace water
