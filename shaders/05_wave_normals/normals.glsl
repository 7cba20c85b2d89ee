// Chapter 05's lesson in GLSL: the surface normal estimated from the height volume
// (normals.method), its debug views, and the sun's light on the water (the tint shaded by N.L,
// the glints). The C++ side that sets these uniforms is chapters/05_wave_normals/lit_waves.cpp.
//
// The method and the view are compiled in, not branched on (NORMALS_METHOD, NORMALS_VIEW from
// LitWaves::shaderDefines()), so that a pixel pays only for the taps of the method in use.
#ifndef NORMALS_METHOD
#define NORMALS_METHOD 0  // 0 threePoint, 1 forward, 2 central, 3 analytic
#endif
#ifndef NORMALS_VIEW
#define NORMALS_VIEW 0  // 0 shaded, 1 the normal as a colour, 2 its error as heat
#endif
#include "01_ads_lighting/lighting.glsl"
#include "02_reflection_refraction/params.glsl"
#include "04_sine_waves/waves.glsl"
#include "04_sine_waves/height_volume.glsl"
#include "05_wave_normals/height_normals.glsl"
#include "05_wave_normals/params.glsl"

uniform HeightVolume field;        // the volume as heights in metres (normals.strength applied)
uniform Wave waveList[kMaxWaves];  // the waves as built (for the exact normal)
uniform int waveCount;
uniform float waveScale;           // paper units per metre
uniform float waveHeightScale;     // metres per paper unit in the heights the normals see
uniform float time;

// The exact normal of the waves alone (normals.method=analytic, and the error view's reference).
vec3 exactWaveNormal(vec2 xz) {
    return analyticWaveNormal(waveList, waveCount, xz, time, waveHeightScale, waveScale);
}

// The surface normal at xz from the height volume, world space, up (+y), by the method
// compiled in.
vec3 volumeNormal(vec2 xz) {
#if NORMALS_METHOD == 0
    return volumeThreePointNormal(heightVolume, field, xz, normals.step);
#elif NORMALS_METHOD == 1
    return volumeForwardNormal(heightVolume, field, xz, normals.step);
#elif NORMALS_METHOD == 2
    return volumeCentralNormal(heightVolume, field, xz, normals.step);
#else
    return exactWaveNormal(xz);
#endif
}

// Black (no error) through red and yellow to white (normals.errorScale degrees or more).
vec3 normalErrorHeat(float degrees) {
    float x = clamp(degrees / normals.errorScale, 0.0, 1.0) * 3.0;
    return clamp(vec3(x, x - 1.0, x - 2.0), 0.0, 1.0);
}

// normals.view: false for the shaded water; otherwise `color` is the normal as a colour, or its
// angle to the exact normal as heat.
bool normalsDebugView(vec3 n, vec2 xz, out vec4 color) {
#if NORMALS_VIEW == 1
    color = vec4(n * 0.5 + 0.5, 1.0);  // x, y, z in [-1, 1] -> r, g, b in [0, 1]
    return true;
#elif NORMALS_VIEW == 2
    vec3 exact = exactWaveNormal(xz);
    color = vec4(normalErrorHeat(degrees(acos(clamp(dot(n, exact), -1.0, 1.0)))), 1.0);
    return true;
#else
    color = vec4(0.0);
    return false;
#endif
}

// The water's own colour lit by the sun: ambient plus N.L on the side facing the camera (from
// below, the underside faces it and the sun lies behind: no diffuse light there).
vec3 shadedTint(vec3 n, bool below) {
    vec3 shade = ambientTerm(sun.ambient, vec3(1.0)) +
                 (below ? vec3(0.0) : diffuseTerm(sun.color, vec3(1.0), n, sun.direction));
    return water.tint * mix(vec3(1.0), shade, lighting.diffuse);
}

// The sun's glint: Blinn-Phong from above; from below, the sun shining through the waves where
// the refracted sunlight comes straight at the camera.
vec3 sunGlint(vec3 n, vec3 toViewer, bool below) {
    float glint;
    if (below) {
        vec3 through = refract(-sun.direction, n, 1.0 / 1.333);
        glint = pow(max(dot(through, toViewer), 0.0), lighting.shininess);
    } else {
        glint = blinnPhongSpecular(n, sun.direction, toViewer, lighting.shininess);
    }
    return specularTerm(sun.color, vec3(lighting.specular), glint);
}
