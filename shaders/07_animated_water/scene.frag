#version 330 core
// The pool's solids with chapter 06's fog and distortion, now lit under water by the sun that
// came through the moving waves: bent by the surface's normal where its light entered, dimmed
// by (1 - F) at the entry and by the water along the way. This chapter's step first, then
// chapter 06's scene.
#include "02_reflection_refraction/scene_surface.glsl"
#include "06_fresnel_fog/map_normals.glsl"
#include "06_fresnel_fog/atmosphere.glsl"
#include "07_animated_water/underwater_light.glsl"
#ifndef SUNLIGHT_REFRACTED
#define SUNLIGHT_REFRACTED 1  // sunlight.refracted, compiled in
#endif

// Compiled only into the passes that look at the water's side (WATER_SIDE): the others see the
// air, where the sun comes straight; and only with sunlight.refracted on (off, the sun comes
// unbent, as in chapter 06).
#ifndef SCENE_SUN_LIGHT
#define SCENE_SUN_LIGHT
vec3 sunLightAt(vec3 worldPosition, out vec3 toSun) {
    toSun = sun.direction;
#if WATER_SIDE && SUNLIGHT_REFRACTED
    if (worldPosition.y >= water.height) {
        return sun.color;
    }
    // The light that reaches this point entered where the refracted sun ray through it meets
    // the surface: found on the flat plane, then bent by the waves' normal there, not the
    // normal straight above the point.
    vec3 flatDown = refractedSunDirection(sun.direction, vec3(0.0, 1.0, 0.0), water.ior);
    vec3 entry = surfaceEntryPoint(worldPosition, flatDown, water.height);
    vec3 n = mapNormal(entry.xz);
    vec3 down = refractedSunDirection(sun.direction, n, water.ior);
    if (down == vec3(0.0)) {
        return vec3(0.0);
    }
    toSun = -down;
    vec3 sigma = clearWaterAbsorption() * underwater.absorption;
    return sun.color * underwaterSunLight(sun.direction, n, water.ior,
                                          water.height - worldPosition.y, sigma);
#else
    return sun.color;
#endif
}
#endif

#include "06_fresnel_fog/scene.frag"
