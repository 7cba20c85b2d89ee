// The sun's shadows (chapters/08_caustics/sun_shadows.hpp): two depth maps of the solids, one
// seen from the sun and one seen along the light's way under the flat water. A point is lit
// where nothing lies nearer to the light in them.
#include "02_reflection_refraction/params.glsl"
#include "07_animated_water/underwater_light.glsl"
// Set by the scene's passes (PoolWater::solidsProgram); the photon pass has no side.
#ifndef WATER_SIDE
#define WATER_SIDE 0  // the pass looks at what lies under the water
#endif
#ifndef BOTH_SIDES
#define BOTH_SIDES 0  // the pass draws both sides of the surface (a camera diving through it)
#endif

uniform sampler2DShadow shadowAbove;  // the solids seen from the sun
uniform sampler2DShadow shadowBelow;  // the solids under the water, along the refracted light
uniform mat4 shadowAboveMatrix;       // world -> (s, t, depth) in the map
uniform mat4 shadowBelowMatrix;

// 1 lit, 0 in shadow (between at a shadow's edge), 1 outside the map.
float visibleIn(sampler2DShadow map, mat4 toMap, vec3 p) {
    vec3 m = (toMap * vec4(p, 1.0)).xyz;
    if (any(lessThan(m, vec3(0.0))) || any(greaterThan(m, vec3(1.0)))) {
        return 1.0;
    }
    return texture(map, vec3(m.xy, m.z - 0.0015));
}

// Where the light that reaches a point under the water came through the flat surface.
vec3 lightEntryPoint(vec3 p) {
    vec3 flatDown = refractedSunDirection(sun.direction, vec3(0.0, 1.0, 0.0), water.ior);
    return surfaceEntryPoint(p, flatDown, water.height);
}

// The sun's light at a point: above the water, nothing between it and the sun; under the
// water, nothing between the sun and where its light came in, nor between there and the point.
// A pass that sees only the air side draws no point under the water: the under-water case
// is compiled only into the passes that may (WATER_SIDE, BOTH_SIDES), so the others do not pay
// for it (a driver that shades pixels in lockstep runs both sides of a branch).
float sunVisibility(vec3 p) {
#if WATER_SIDE || BOTH_SIDES
    if (p.y >= water.height) {
        return visibleIn(shadowAbove, shadowAboveMatrix, p);
    }
    return visibleIn(shadowAbove, shadowAboveMatrix, lightEntryPoint(p)) *
           visibleIn(shadowBelow, shadowBelowMatrix, p);
#else
    return visibleIn(shadowAbove, shadowAboveMatrix, p);
#endif
}
