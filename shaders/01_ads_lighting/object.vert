#version 330 core
// Transforms a mesh vertex; lighting happens per fragment in world space.
layout(location = 0) in vec3 inPosition;
layout(location = 1) in vec3 inNormal;
layout(location = 2) in vec2 inUv;

uniform mat4 model;
uniform mat4 normalMatrix;  // inverse transpose of the model matrix's upper 3x3
uniform mat4 view;
uniform mat4 projection;

out vec3 worldPosition;
out vec3 worldNormal;
out vec2 uv;

void main() {
    vec4 world = model * vec4(inPosition, 1.0);
    worldPosition = world.xyz;
    worldNormal = mat3(normalMatrix) * inNormal;
    uv = inUv;
    gl_Position = projection * view * world;
}
