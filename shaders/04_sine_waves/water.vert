#version 330 core
// Chapter 02's water surface, moved up and down by the height volume at this point and this
// time when it is a grid (waves.displace). This chapter's step first, then chapter 02's.
#include "02_reflection_refraction/params.glsl"
#include "04_sine_waves/height_volume.glsl"
#include "04_sine_waves/params.glsl"

uniform bool displaced;

#ifndef WATER_SURFACE_POINT
#define WATER_SURFACE_POINT
vec3 surfacePoint(vec3 onPlane) {
    if (displaced) {
        // A vertex shader has no derivatives for choosing a mip level: level 0, the only one.
        float value = textureLod(heightVolume, volumeCoordinate(onPlane.xz), 0.0).r;
        onPlane.y += waves.height * (value - heightMean);
    }
    return onPlane;
}
#endif

#include "02_reflection_refraction/water.vert"
