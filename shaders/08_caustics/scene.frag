#version 330 core
// The pool's solids with everything before (chapter 06's fog and distortion, chapter 07's sun
// under the waves), and now caustics on what lies under the water: the light that the moving
// surface gathers and spreads. Two models (caustics.model):
//   bands:   the course paper's (1 - |sin(2 pi noise(w p))|)^sharpness, looked up where the refracted
//            sun ray through the point meets the surface, so the bands bend with the waves;
//   photons: the surface's light projected along the refracted rays onto the floor (the
//            caustics pass, caustics.vert / caustics.frag), read where this point's light lands.
#include "02_reflection_refraction/scene_surface.glsl"
#include "06_fresnel_fog/atmosphere.glsl"
#include "07_animated_water/underwater_sun.glsl"
#include "08_caustics/caustics.glsl"
#include "08_caustics/params.glsl"
#include "08_caustics/photon_light.glsl"
#include "08_caustics/sun_shadows.glsl"
#ifndef SUN_SHADOWS
#define SUN_SHADOWS 1  // shadows.sun, compiled in
#endif
#ifndef CAUSTICS_PHOTONS
#define CAUSTICS_PHOTONS 0  // caustics.model: 0 bands, 1 photons (compiled in)
#endif

// Under water, in the passes that look at the water's side (WATER_SIDE): the photons' light on
// the floor and the lit walls; elsewhere chapter 07's sun through the waves. Both less what the
// solids keep from the point (SUN_SHADOWS; the photons' light already lacks what the solids keep
// from the surface).
#ifndef SCENE_SUN_LIGHT
#define SCENE_SUN_LIGHT
vec3 sunLightAt(vec3 worldPosition, vec3 normal, out vec3 toSun) {
#if WATER_SIDE && CAUSTICS_PHOTONS
    if (worldPosition.y < water.height && onNet(worldPosition, normal)) {
        vec3 photons = photonSunLight(worldPosition, normal, toSun);
#if SUN_SHADOWS
        photons *= visibleIn(shadowBelow, shadowBelowMatrix, worldPosition);
#endif
        return photons;
    }
#endif
#if WATER_SIDE && SUNLIGHT_REFRACTED
    vec3 light = refractedSunLight(worldPosition, toSun);
#else
    toSun = sun.direction;
    vec3 light = sun.color;
#endif
#if SUN_SHADOWS
    light *= sunVisibility(worldPosition);
#endif
    return light;
}
#endif

// The course paper's bands, added on what lies under the water, in the light that reaches it.
// Compiled only into the passes that look at the water's side (WATER_SIDE) and with the bands:
// nothing in the air has caustics, and the photons' light is in sunLightAt.
#ifndef SCENE_EXTRA_LIGHT
#define SCENE_EXTRA_LIGHT
vec3 extraLight(vec3 worldPosition, vec3 normal, vec3 diffuseColor, vec3 light, vec3 toSun) {
#if WATER_SIDE && !CAUSTICS_PHOTONS
    if (worldPosition.y >= water.height || caustics.intensity <= 0.0) {
        return vec3(0.0);
    }
    float facing = max(dot(normal, toSun), 0.0);
    // Where this point's light came through the surface (on the flat plane).
    vec3 flatDown = refractedSunDirection(sun.direction, vec3(0.0, 1.0, 0.0), water.ior);
    vec3 entry = surfaceEntryPoint(worldPosition, flatDown, water.height);
    vec2 at = bandLookupPosition(entry.xz, caustics.frequency);
    float value = texture(heightMap, at / poolWidth + 0.5).r;  // the volume at this time
    float band = lightBand(value, caustics.sharpness);
    // Added with its tint, in the light that reaches here, each band at most the tint.
    return clamp(caustics.tint * caustics.intensity * band * light * facing, 0.0, 1.0);
#else
    return vec3(0.0);
#endif
}
#endif

#include "07_animated_water/scene.frag"
