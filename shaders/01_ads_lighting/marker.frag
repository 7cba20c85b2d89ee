#version 330 core
// The light's marker: drawn in the light's own colour, unlit.
struct LightParams {
    vec3 color;
    float intensity;
};
uniform LightParams light;

out vec4 fragColor;

void main() {
    fragColor = vec4(min(light.color * max(light.intensity, 0.35), vec3(1.0)), 1.0);
}
