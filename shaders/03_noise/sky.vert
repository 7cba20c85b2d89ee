#version 330 core
// The sky box: a cube around the camera, drawn at the far plane (depth 1).
#include "common/water.glsl"

layout(location = 0) in vec3 inPosition;

uniform mat4 view;
uniform mat4 projection;
uniform vec3 cameraPosition;
uniform vec4 clipPlane;

out vec3 direction;

void main() {
    direction = inPosition;
    // Rotation only: the sky is infinitely far away.
    vec4 clip = projection * vec4(mat3(view) * inPosition, 1.0);
    gl_Position = clip.xyww;
    // For clipping, the sky stands far out in its direction.
    gl_ClipDistance[0] = clipDistance(clipPlane, cameraPosition + normalize(inPosition) * 100.0);
}
