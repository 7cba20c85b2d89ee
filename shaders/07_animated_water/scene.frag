#version 330 core
// The pool's solids with chapter 06's fog and distortion, now lit under water by the sun that
// came through the moving waves (underwater_sun.glsl). This chapter's step first, then chapter
// 06's scene.
#include "02_reflection_refraction/scene_surface.glsl"
#include "06_fresnel_fog/atmosphere.glsl"
#include "07_animated_water/underwater_sun.glsl"
#ifndef SUNLIGHT_REFRACTED
#define SUNLIGHT_REFRACTED 1  // sunlight.refracted, compiled in
#endif

// Compiled only into the passes that look at the water's side (WATER_SIDE): the others see the
// air, where the sun comes straight; and only with sunlight.refracted on (off, the sun comes
// unbent, as in chapter 06).
#ifndef SCENE_SUN_LIGHT
#define SCENE_SUN_LIGHT
vec3 sunLightAt(vec3 worldPosition, vec3 normal, out vec3 toSun) {
#if WATER_SIDE && SUNLIGHT_REFRACTED
    return refractedSunLight(worldPosition, toSun);
#else
    toSun = sun.direction;
    return sun.color;
#endif
}
#endif

#include "06_fresnel_fog/scene.frag"
