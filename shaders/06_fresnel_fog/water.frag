#version 330 core
// Chapter 05's lit water, now with the course paper's section 5: the reflection and refraction lookups
// move with the wave normal (distortion), they are mixed by the Fresnel weight F of the view
// angle instead of a fixed share, F = F0 + (1 - F0)(1 - cos)^5 with F0 from water.ior, and the
// air or water between the camera and the surface fogs it. The heights, and so the normals,
// come from the height map now (height_map.glsl). This chapter's steps first, then chapter 05's.
#include "02_reflection_refraction/water_surface.glsl"
#include "03_noise/noise_on_water.glsl"
#include "06_fresnel_fog/map_normals.glsl"
#include "06_fresnel_fog/surface.glsl"
#include "06_fresnel_fog/atmosphere.glsl"

// F for this fragment's view: the angle between the view and the normal on the camera's side.
float viewFresnel(vec3 n) {
    vec3 toViewer = normalize(cameraPosition - worldPosition);
    vec3 facing = cameraBelow ? -n : n;
    return fresnelWeight(max(dot(facing, toViewer), 0.0), cameraBelow);
}

#ifndef WATER_SURFACE_NORMAL
#define WATER_SURFACE_NORMAL
vec3 surfaceNormal(vec2 xz) {
    return mapNormal(xz);
}
#endif

// fresnel.view=weight: F as grey (after chapter 05's normal and error views).
#ifndef WATER_SHOWN_AS_DEBUG
#define WATER_SHOWN_AS_DEBUG
bool shownAsDebug(vec3 n, out vec4 color) {
    if (normalsDebugView(n, worldPosition.xz, color)) {
        return true;
    }
    color = vec4(vec3(viewFresnel(n)), 1.0);
    return fresnel.view == 1;
}
#endif

// F * reflection + (1 - F) * refraction, the lookups moved by the normal.
#ifndef WATER_SEEN_IN_THE_SURFACE
#define WATER_SEEN_IN_THE_SURFACE
vec3 seenInTheSurface(vec2 screen, vec3 n) {
    return reflectedAndRefracted(screen, n, viewFresnel(n));
}
#endif

#ifndef WATER_SURFACE_VALUE
#define WATER_SURFACE_VALUE
float surfaceValue(vec2 xz) {
    return mapValue(xz);
}
#endif

// From the camera to the surface: air above, water below.
#ifndef WATER_ALONG_THE_VIEW
#define WATER_ALONG_THE_VIEW
vec3 alongTheView(vec3 color) {
    return throughMedium(color, distance(cameraPosition, worldPosition), cameraBelow);
}
#endif

#include "05_wave_normals/water.frag"
