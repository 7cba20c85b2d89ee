#version 330 core
// The water surface: the reflection and refraction textures, sampled where this fragment
// lies on the screen, mixed and tinted.
#include "common/water.glsl"
#include "02_reflection_refraction/params.glsl"

in vec4 clipPosition;
in vec3 worldPosition;

uniform sampler2D reflectionTexture;
uniform sampler2D refractionTexture;
uniform bool cameraBelow;

out vec4 fragColor;

void main() {
    vec2 screen = projectedTexCoord(clipPosition);
    vec3 reflection = texture(reflectionTexture, screen).rgb;
    vec3 refraction = texture(refractionTexture, screen).rgb;
    // Above: reflection = the sky and what stands above, refraction = the pool.
    // Below: reflection = the pool mirrored in the underside, refraction = the sky.
    vec3 color = mix(refraction, reflection, water.reflectivity);
    color = mix(color, water.tint, water.tintStrength * (cameraBelow ? 0.5 : 1.0));
    fragColor = vec4(color, 1.0);
}
