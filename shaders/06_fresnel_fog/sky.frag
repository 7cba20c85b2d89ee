#version 330 core
// The sky, fading into the course paper's light purple fog below fog.skyHeight, which hides the sky
// box's horizon. The sky is seen only through air. This chapter's step, then chapter 02's sky.
#include "06_fresnel_fog/atmosphere.glsl"

#ifndef SKY_ALONG_VIEW
#define SKY_ALONG_VIEW
vec3 skyAlongView(vec3 skyColor, vec3 direction) {
    if (fogModel == 0) {
        return skyColor;
    }
    return mix(fog.color, skyColor, skyFog(normalize(direction).y, fog.skyHeight));
}
#endif

#include "02_reflection_refraction/sky.frag"
