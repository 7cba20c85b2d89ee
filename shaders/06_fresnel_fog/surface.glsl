// The Fresnel weight of the view angle (fresnel.model, water.ior), and the reflection and
// refraction looked up where the wave normal moves them (distortion.*), except where the
// refraction would show something in front of the surface: the steps of this chapter's water.
#include "02_reflection_refraction/water_surface.glsl"
#include "06_fresnel_fog/optics.glsl"
#include "06_fresnel_fog/params.glsl"

// The Fresnel model is compiled in (FRESNEL_MODEL, from the chapter; so is the camera's side,
// CAMERA_BELOW): the branches on these constants are folded away.
#ifndef FRESNEL_MODEL
#define FRESNEL_MODEL 0
#endif
const int fresnelModel = FRESNEL_MODEL;

uniform sampler2D refractionDepth;  // the refraction pass's depth (window depth, 0 .. 1)
uniform vec2 depthRange;            // the camera's near and far planes

// The share of the reflection, F, for a view at cosTheta to the normal on the camera's side.
// From below, the light goes from water (n1 = ior) into air: past the critical angle F = 1.
float fresnelWeight(float cosTheta, bool below) {
    float n1 = below ? water.ior : 1.0;
    float n2 = below ? 1.0 : water.ior;
    if (fresnelModel == 0) {
        return schlickFresnelDirectional(cosTheta, n1, n2);
    }
    if (fresnelModel == 1) {
        return exactFresnel(cosTheta, n1, n2);
    }
    if (fresnelModel == 3) {
        return textbookFresnel(cosTheta);
    }
    return water.reflectivity;
}

// Eye distance of a window depth (perspective projection).
float linearDepth(float depth) {
    float near = depthRange.x;
    float far = depthRange.y;
    return near * far / (far - depth * (far - near));
}

// F * reflection + (1 - F) * refraction, looked up at the screen position `screen` moved by the
// normal n (the projective model), kept inside the textures; where the moved refraction lookup
// lands on something nearer than this fragment, it stays where it was.
vec3 reflectedAndRefracted(vec2 screen, vec3 n, float F) {
    vec2 reflectAt = screen;
    vec2 refractAt = screen;
    vec2 offset = distortion.model == 0 ? n.xz * distortion.strength : vec2(0.0);
    if (offset != vec2(0.0)) {
        reflectAt = clamp(screen + offset, vec2(0.001), vec2(0.999));
        refractAt = clamp(screen - offset, vec2(0.001), vec2(0.999));
        // From above, depth 1 is where the refraction pass drew nothing (past the clipped tops
        // of the walls): its clear colour must not show either. (From below it is the sky.)
        float depth = texture(refractionDepth, refractAt).r;
        if (distortion.fade && (linearDepth(depth) < linearDepth(gl_FragCoord.z) ||
                                (!cameraBelow && depth >= 1.0))) {
            refractAt = screen;
        }
    }
    vec3 reflection = texture(reflectionTexture, reflectAt).rgb;
    vec3 refraction = texture(refractionTexture, refractAt).rgb;
    return mix(refraction, reflection, F);
}
