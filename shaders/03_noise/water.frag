#version 330 core
// Chapter 02's water with the turbulence of the noise volume on it: the texture that the wave
// chapters will turn into waves. This chapter's steps first, then chapter 02's water for the
// rest (02_reflection_refraction/water.frag lists the steps).
#include "02_reflection_refraction/water_surface.glsl"
#include "03_noise/noise_volume.glsl"
#include "03_noise/noise_on_water.glsl"

#ifndef WATER_SURFACE_VALUE
#define WATER_SURFACE_VALUE
float surfaceValue(vec2 xz) {
    return texture(noiseVolume, volumeCoordinate(xz)).r;
}
#endif

#ifndef WATER_ON_THE_SURFACE
#define WATER_ON_THE_SURFACE
vec3 onTheSurface(vec3 color, vec3 n) {
    return noiseOnWater(color, surfaceValue(worldPosition.xz));
}
#endif

#include "02_reflection_refraction/water.frag"
