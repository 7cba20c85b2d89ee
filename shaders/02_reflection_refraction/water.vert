#version 330 core
// The water surface at y = water.height. One step is a function that a later chapter may change
// (its water.vert defines it under WATER_SURFACE_POINT, then includes this file):
//
//   vec3 surfacePoint(vec3 onPlane)
//       where a point of the plane is drawn (chapter 04: moved up and down by the waves).
layout(location = 0) in vec3 inPosition;

#include "02_reflection_refraction/params.glsl"
uniform mat4 view;
uniform mat4 projection;

out vec4 clipPosition;
out vec3 worldPosition;

#ifndef WATER_SURFACE_POINT
vec3 surfacePoint(vec3 onPlane) {
    return onPlane;
}
#endif

void main() {
    worldPosition = surfacePoint(inPosition + vec3(0.0, water.height, 0.0));
    clipPosition = projection * view * vec4(worldPosition, 1.0);
    gl_ClipDistance[0] = 1.0;
    gl_Position = clipPosition;
}
