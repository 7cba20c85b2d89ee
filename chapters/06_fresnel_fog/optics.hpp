// Optics of the water surface: Fresnel reflectance (exact, Schlick, and the textbook's curve),
// refraction with Snell's law, total internal reflection and the critical angle. The C++ twin
// of shaders/06_fresnel_fog/optics.glsl (tested against it on the driver in
// tests/gl/test_parity_optics.cpp). Chapter 06 teaches it; chapters 07 and 08 light the
// underwater scene with it.
//
// Conventions, the same for every function here:
//  - cosThetaI is the cosine of the angle between the incoming ray and the surface normal on
//    the side the light comes from (dot(-incident, normal) = dot(toViewer, normal)); values
//    outside [0, 1] are clamped into it.
//  - n1 is the index of refraction on the side the light comes from, n2 on the other side:
//    from the air into the water (1, 1.333), from under the water out (1.333, 1).
//  - F is the fraction of the light that is reflected; 1 - F is transmitted.
#pragma once

#include <glm/vec3.hpp>

namespace water {

constexpr float kIorAir = 1.0f;
// Fresh water at 20 degrees C for visible light (589 nm: 1.3330).
constexpr float kIorWater = 1.333f;

// Reflectance at normal incidence: F0 = ((n1 - n2) / (n1 + n2))^2, the same in both
// directions. 0.0204 for air and water: (0.333 / 2.333)^2.
float fresnelF0(float n1, float n2);

// Schlick's approximation F = F0 + (1 - F0)(1 - cos theta)^5: F0 at normal incidence, 1 at
// grazing. It knows nothing of total internal reflection: with the water-side angle from
// below it stays near F0 where the exact answer is already 1 (use
// schlickFresnelDirectional there).
float schlickFresnel(float cosTheta, float f0);

// The Fresnel equations for unpolarised light: the mean of
//   Rs = ((n1 cos i - n2 cos t) / (n1 cos i + n2 cos t))^2 and
//   Rp = ((n1 cos t - n2 cos i) / (n1 cos t + n2 cos i))^2,
// with sin t = (n1 / n2) sin i (Snell). Under total internal reflection (sin t > 1, only
// possible when n1 > n2) F = 1. Where n1 = n2 there is no surface, and F = 0 at every angle.
float exactFresnel(float cosThetaI, float n1, float n2);

// Schlick that also holds from the dense side. The exact reflectance is the same for a ray
// and its reversed refracted ray, so Schlick is evaluated with the cosine of the angle on the
// thinner side: the transmitted angle when n1 > n2 (and F = 1 under total internal
// reflection), the incident angle otherwise. From above this is plain Schlick. Its largest
// difference from exactFresnel is 0.059 in both directions (tests/unit/test_optics.cpp).
float schlickFresnelDirectional(float cosThetaI, float n1, float n2);

// The textbook's heuristic curve, as the published ports of Gordon & Clevenger's water chapter
// ("Computer Graphics Programming in OpenGL with C++") write it in the water's fragment
// shader, with theta = acos(cosTheta) in radians between the view vector and the flat
// surface's normal:
//   fresnel = clamp(theta - 0.3, 0, 1)^3,    colour = mix(refraction, reflection, fresnel).
// Kept so students see why it is wrong: it is 0 up to 17.2 degrees (water reflects 2%
// there), reaches 1 already at 74.5 degrees, and at 60 degrees gives 0.42 where the Fresnel
// equations give 0.06. (Found in several independent copies of the port; one copy has the
// offset 0.1 instead of 0.3. The book's own listing was not available to check against.)
float textbookFresnel(float cosTheta);

// GLSL's refract(): the direction of `incident` after crossing a surface with unit normal
// `normal` (facing the incident side, dot(incident, normal) < 0), eta = n1 / n2:
//   k = 1 - eta^2 (1 - dot(n, i)^2);  k < 0: total internal reflection, returns (0, 0, 0);
//   otherwise eta i - (eta dot(n, i) + sqrt(k)) n.
// `incident` and `normal` must be unit vectors; then the result is one too.
glm::vec3 refractDirection(glm::vec3 incident, glm::vec3 normal, float eta);

// The angle of incidence past which light going from n1 into n2 (n1 > n2) is totally
// reflected: asin(n2 / n1), in degrees. 48.59 for water to air. 90 when n1 <= n2 (there is
// no total internal reflection).
float criticalAngleDegrees(float n1, float n2);

// The full opening angle of Snell's window, the cone in which a diver sees the world above
// the surface: twice the critical angle from the dense side. 97.2 degrees under water.
float snellWindowDegrees(float nWater, float nAir);

}  // namespace water
