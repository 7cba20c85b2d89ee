#version 330 core
// The pool's solids with everything before (chapter 06's fog and distortion, chapter 07's sun
// under the waves), and now caustics on what lies under the water: the light that the moving
// surface gathers and spreads. Two models (caustics.model):
//   bands:   the seed's (1 - |sin(2 pi noise(w p))|)^sharpness, looked up where the refracted
//            sun ray through the point meets the surface, so the bands bend with the waves;
//   photons: the surface's light projected along the refracted rays onto the floor (the
//            caustics pass, caustics.vert / caustics.frag), read where this point's light lands.
#include "02_reflection_refraction/scene_surface.glsl"
#include "06_fresnel_fog/map_normals.glsl"
#include "08_caustics/caustics.glsl"
#include "08_caustics/params.glsl"
#ifndef CAUSTICS_PHOTONS
#define CAUSTICS_PHOTONS 0  // caustics.model: 0 bands, 1 photons (compiled in)
#endif

uniform sampler2D causticsTexture;  // photons: the light gathered on the floor, 1 = evenly lit
uniform float floorY;

// Compiled only into the passes that look at the water's side (WATER_SIDE): nothing in the
// air has caustics.
#ifndef SCENE_EXTRA_LIGHT
#define SCENE_EXTRA_LIGHT
vec3 extraLight(vec3 worldPosition, vec3 normal, vec3 diffuseColor, vec3 light, vec3 toSun) {
#if WATER_SIDE
    if (worldPosition.y >= water.height || caustics.intensity <= 0.0) {
        return vec3(0.0);
    }
    float facing = max(dot(normal, toSun), 0.0);
    // Where this point's light came through the surface (on the flat plane).
    vec3 flatDown = refractedSunDirection(sun.direction, vec3(0.0, 1.0, 0.0), water.ior);
#if !CAUSTICS_PHOTONS
    vec3 entry = surfaceEntryPoint(worldPosition, flatDown, water.height);
    vec2 at = bandLookupPosition(entry.xz, caustics.frequency);
    float noise = texture(heightMap, at / poolWidth + 0.5).r;  // the volume at this time
    float band = lightBand(noise, caustics.sharpness);
    // Added with its tint, in the light that reaches here, each band at most the tint.
    return clamp(caustics.tint * caustics.intensity * band * light * facing, 0.0, 1.0);
#else
    // Photons: the gathering where this point's light continues to the floor; 1 is the light
    // the flat surface would give, already in the ADS terms: add the difference.
    vec3 landed = projectToPlane(worldPosition, flatDown, floorY);
    float gathered = texture(causticsTexture, landed.xz / poolWidth + 0.5).r;
    return caustics.tint * caustics.intensity * (gathered - 1.0) * light * facing * diffuseColor;
#endif
#else
    return vec3(0.0);
#endif
}
#endif

#include "07_animated_water/scene.frag"
