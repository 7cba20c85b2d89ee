#version 330 core
// Chapter 04's water, now lit: the surface normal is estimated from the height volume at this
// point and time (normals.method), and the sun's light on it follows chapter 01's ADS terms, so
// glints run along the waves. Debug views show the normal as a colour and its angular error
// against the exact normal of the waves. This chapter's steps first, then chapter 04's water.
#include "02_reflection_refraction/water_surface.glsl"
#include "03_noise/noise_on_water.glsl"
#include "05_wave_normals/normals.glsl"

#ifndef WATER_SURFACE_NORMAL
#define WATER_SURFACE_NORMAL
vec3 surfaceNormal(vec2 xz) {
    return volumeNormal(xz);
}
#endif

#ifndef WATER_SHOWN_AS_DEBUG
#define WATER_SHOWN_AS_DEBUG
bool shownAsDebug(vec3 n, out vec4 color) {
    return normalsDebugView(n, worldPosition.xz, color);
}
#endif

#ifndef WATER_TINT
#define WATER_TINT
vec3 waterTint(vec3 n) {
    return shadedTint(n, cameraBelow);
}
#endif

// Above, the top of the surface faces the camera and the sun. Below, the underside faces the
// camera and the sun lies behind it: the glint a diver sees is the sun shining through.
#ifndef WATER_ON_THE_SURFACE
#define WATER_ON_THE_SURFACE
vec3 onTheSurface(vec3 color, vec3 n) {
    vec3 toViewer = normalize(cameraPosition - worldPosition);
    return noiseOnWater(color, surfaceValue(worldPosition.xz)) + sunGlint(n, toViewer, cameraBelow);
}
#endif

#include "04_sine_waves/water.frag"
