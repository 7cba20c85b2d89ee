#version 330 core
// The pool, the deck and the objects, clipped to one side of the water plane: the reflection
// and the main pass keep the camera's side, the refraction pass the far side.
#include "02_reflection_refraction/water.glsl"

layout(location = 0) in vec3 inPosition;
layout(location = 1) in vec3 inNormal;
layout(location = 2) in vec2 inUv;

uniform mat4 model;
uniform mat4 normalMatrix;
uniform mat4 view;
uniform mat4 projection;
uniform vec4 clipPlane;
uniform vec2 uvScale;

out vec3 worldPosition;
out vec3 worldNormal;
out vec2 uv;

void main() {
    vec4 world = model * vec4(inPosition, 1.0);
    worldPosition = world.xyz;
    worldNormal = mat3(normalMatrix) * inNormal;
    uv = inUv * uvScale;
    gl_ClipDistance[0] = clipDistance(clipPlane, world.xyz);
    gl_Position = projection * view * world;
}
