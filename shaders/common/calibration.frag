#version 330 core
// The calibration pass that defines the benchmark's unit U (common/app/calibration.cpp): a
// textured, lit surface covering the screen, the kind of work every chapter does per pixel.
// One bilinear fetch from an RGBA8 texture of the screen's size, lit by a diffuse and a
// Blinn-Phong term (exponent 32) with a normal made of the texture coordinate: chapter 01's
// terms, written out here so that the unit does not depend on any chapter's code.

in vec2 uv;
uniform sampler2D surfaceTexture;
out vec4 fragColor;

void main() {
    vec3 albedo = texture(surfaceTexture, uv).rgb;
    vec3 n = normalize(vec3(uv - 0.5, 1.0));
    const vec3 toLight = normalize(vec3(0.3, 0.5, 0.8));
    const vec3 toViewer = vec3(0.0, 0.0, 1.0);
    float diffuse = max(dot(n, toLight), 0.0);
    float specular = diffuse > 0.0 ? pow(max(dot(n, normalize(toLight + toViewer)), 0.0), 32.0) : 0.0;
    vec3 color = albedo * diffuse + vec3(0.5) * specular;
    fragColor = vec4(color, 1.0);
}
