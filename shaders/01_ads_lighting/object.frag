#version 330 core
// Per-fragment ADS lighting in world space:
//   I = I_global*k_a + I_light*k_d*max(N.L,0) + I_light*k_s*max(R.V,0)^alpha
#include "01_ads_lighting/lighting.glsl"

in vec3 worldPosition;
in vec3 worldNormal;
in vec2 uv;

struct LightParams {
    vec3 position;   // world space
    vec3 color;
    float intensity;
    vec3 ambient;    // I_global
};
struct ShadingParams {
    int terms;       // 0 all, 1 ambient, 2 diffuse, 3 specular
    int model;       // 0 Phong, 1 Blinn-Phong
    float blinnScale;
};
struct MaterialParams {
    vec3 ambient;    // k_a
    vec3 diffuse;    // k_d
    vec3 specular;   // k_s
    float shininess; // alpha
};
uniform LightParams light;
uniform ShadingParams shading;
uniform MaterialParams material;
uniform vec3 cameraPosition;

out vec4 fragColor;

void main() {
    vec3 n = normalize(worldNormal);
    vec3 toLight = normalize(light.position - worldPosition);
    vec3 toViewer = normalize(cameraPosition - worldPosition);
    vec3 lightColor = light.color * light.intensity;

    vec3 ambient = ambientTerm(light.ambient, material.ambient);
    vec3 diffuse = diffuseTerm(lightColor, material.diffuse, n, toLight);
    float factor = shading.model == 0
        ? phongSpecular(n, toLight, toViewer, material.shininess)
        : blinnPhongSpecular(n, toLight, toViewer, material.shininess * shading.blinnScale);
    vec3 specular = specularTerm(lightColor, material.specular, factor);

    vec3 color = ambient + diffuse + specular;
    if (shading.terms == 1) color = ambient;
    if (shading.terms == 2) color = diffuse;
    if (shading.terms == 3) color = specular;
    fragColor = vec4(color, 1.0);
}
