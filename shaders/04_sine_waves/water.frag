#version 330 core
// Chapter 03's water, now showing the height volume - the turbulence with the sine waves built
// in - at the current time instead of a fixed slice of the turbulence; and the displaced grid's
// lines. This chapter's steps first, then chapter 03's water for the rest.
#include "02_reflection_refraction/water_surface.glsl"
#include "04_sine_waves/height_volume.glsl"

uniform bool wireframe;  // the grid's lines, drawn over the surface (waves.wireframe)

#ifndef WATER_SHOWN_AS_IS
#define WATER_SHOWN_AS_IS
bool shownAsIs(out vec4 color) {
    color = vec4(0.9, 0.95, 1.0, 1.0);
    return wireframe;
}
#endif

#ifndef WATER_SURFACE_VALUE
#define WATER_SURFACE_VALUE
float surfaceValue(vec2 xz) {
    return texture(heightVolume, volumeCoordinate(xz)).r;
}
#endif

#include "03_noise/water.frag"
