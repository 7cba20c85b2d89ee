// ADS lighting: the GLSL twin of chapters/01_ads_lighting/lighting.cpp (tested against it in
// tests/gl/test_parity_lighting.cpp). Every later chapter lights its scene with it:
// `#include "01_ads_lighting/lighting.glsl"` (the project's shader loader resolves it).

vec3 ambientTerm(vec3 globalAmbient, vec3 ka) {
    return globalAmbient * ka;
}

vec3 diffuseTerm(vec3 lightColor, vec3 kd, vec3 n, vec3 toLight) {
    return lightColor * kd * max(dot(n, toLight), 0.0);
}

float phongSpecular(vec3 n, vec3 toLight, vec3 toViewer, float shininess) {
    if (dot(n, toLight) <= 0.0) {
        return 0.0;
    }
    vec3 r = reflect(-toLight, n);
    return pow(max(dot(r, toViewer), 0.0), shininess);
}

float blinnPhongSpecular(vec3 n, vec3 toLight, vec3 toViewer, float shininess) {
    if (dot(n, toLight) <= 0.0) {
        return 0.0;
    }
    vec3 h = normalize(toLight + toViewer);
    return pow(max(dot(n, h), 0.0), shininess);
}

vec3 specularTerm(vec3 lightColor, vec3 ks, float factor) {
    return lightColor * ks * factor;
}
