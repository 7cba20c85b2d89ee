#version 330 core
// The water surface: the reflection and refraction textures, sampled where this fragment lies
// on the screen, mixed and tinted. Its steps are functions that a later chapter may change: its
// water.frag defines them, each under its guard, and then includes the previous chapter's
// water.frag. The first definition of a step wins, so this file's own versions fill only the
// steps that no later chapter changed:
//
//   bool shownAsIs(out vec4 color)                  WATER_SHOWN_AS_IS
//       a colour instead of the water, before anything else (chapter 04: the wireframe);
//   vec3 surfaceNormal(vec2 xz)                     WATER_SURFACE_NORMAL
//       the surface's normal here, world space, up (chapter 05: from the heights);
//   bool shownAsDebug(vec3 n, out vec4 color)       WATER_SHOWN_AS_DEBUG
//       a debug view instead of the water (chapter 05: the normals; 06: the Fresnel weight);
//   vec3 seenInTheSurface(vec2 screen, vec3 n)      WATER_SEEN_IN_THE_SURFACE
//       the reflection and the refraction, mixed (chapter 06: by Fresnel, the lookups moved);
//   vec3 waterTint(vec3 n)                          WATER_TINT
//       the water's own colour (chapter 05: lit by the sun);
//   vec3 onTheSurface(vec3 color, vec3 n)           WATER_ON_THE_SURFACE
//       what the surface adds (chapter 03: the noise; 05: the sun's glints);
//   vec3 alongTheView(vec3 color)                   WATER_ALONG_THE_VIEW
//       what lies between the camera and the surface does to it (chapter 06: fog).
#include "02_reflection_refraction/water_surface.glsl"
#include "common/color_space.glsl"

#ifndef WATER_SHOWN_AS_IS
bool shownAsIs(out vec4 color) {
    color = vec4(0.0);
    return false;
}
#endif

#ifndef WATER_SURFACE_NORMAL
vec3 surfaceNormal(vec2 xz) {
    return vec3(0.0, 1.0, 0.0);  // the flat plane
}
#endif

#ifndef WATER_SHOWN_AS_DEBUG
bool shownAsDebug(vec3 n, out vec4 color) {
    color = vec4(0.0);
    return false;
}
#endif

#ifndef WATER_SEEN_IN_THE_SURFACE
// Above: reflection = the sky and what stands above, refraction = the pool.
// Below: reflection = the pool mirrored in the underside, refraction = the sky.
vec3 seenInTheSurface(vec2 screen, vec3 n) {
    vec3 reflection = texture(reflectionTexture, screen).rgb;
    vec3 refraction = texture(refractionTexture, screen).rgb;
    return mix(refraction, reflection, water.reflectivity);
}
#endif

#ifndef WATER_TINT
vec3 waterTint(vec3 n) {
    return water.tint;
}
#endif

#ifndef WATER_ON_THE_SURFACE
vec3 onTheSurface(vec3 color, vec3 n) {
    return color;
}
#endif

#ifndef WATER_ALONG_THE_VIEW
vec3 alongTheView(vec3 color) {
    return color;
}
#endif

void main() {
    // The wireframe and the debug views are display colours: decoded, the frame's encoding
    // gives them back as they are.
    vec4 shown;
    if (shownAsIs(shown)) {
        fragColor = vec4(linearFromSrgb(shown.rgb), shown.a);
        return;
    }
    vec3 n = surfaceNormal(worldPosition.xz);
    if (shownAsDebug(n, shown)) {
        fragColor = vec4(linearFromSrgb(shown.rgb), shown.a);
        return;
    }
    vec3 color = seenInTheSurface(projectedTexCoord(clipPosition), n);
    color = mix(color, waterTint(n), water.tintStrength * (cameraBelow ? 0.5 : 1.0));
    color = onTheSurface(color, n);
    fragColor = vec4(alongTheView(color), 1.0);
}
