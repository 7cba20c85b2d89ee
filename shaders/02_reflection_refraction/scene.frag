#version 330 core
// The pool's solids, lit by the sun with chapter 01's ADS terms and the tile texture as their
// ambient and diffuse colour. Five steps of it are functions that a later chapter may change
// (its scene.frag defines them, each under its guard, and then includes this file; the first
// definition of a step wins, so this file's own versions fill only the steps left alone):
//
//   vec2 textureCoordinate(vec2 uv, vec3 worldPosition)        SCENE_TEXTURE_COORDINATE
//       where the tile texture is read (chapter 06's textbook distortion moves it);
//   vec3 shadingNormal(vec3 normal, vec3 worldPosition)        SCENE_SHADING_NORMAL
//       the normal the light sees (chapter 06's textbook model bends it with the waves);
//   vec3 sunLightAt(vec3 worldPosition, vec3 normal, out vec3 toSun)   SCENE_SUN_LIGHT
//       the sunlight that reaches the point with this normal, and where it comes from, so that
//       times max(N.L, 0) it is what the point receives (chapter 07: under water, the sun
//       refracted through the waves; chapter 08: the light the waves gathered there);
//   vec3 extraLight(vec3 worldPosition, vec3 normal, vec3 diffuseColor, vec3 sunLight,
//                   vec3 toSun)                                SCENE_EXTRA_LIGHT
//       light added on top of the ADS terms (chapter 08: caustics);
//   vec3 alongView(vec3 color, vec3 worldPosition)             SCENE_ALONG_VIEW
//       what lies between the camera and the point does to its colour (chapter 06: fog).
//
// Every pass sets `pass` (0 reflection, 1 refraction, 2 the camera's view) and `cameraBelow`
// (the real camera, in every pass).
#include "02_reflection_refraction/scene_surface.glsl"

#ifndef SCENE_TEXTURE_COORDINATE
vec2 textureCoordinate(vec2 uv, vec3 worldPosition) {
    return uv;
}
#endif

#ifndef SCENE_SHADING_NORMAL
vec3 shadingNormal(vec3 normal, vec3 worldPosition) {
    return normal;
}
#endif

#ifndef SCENE_SUN_LIGHT
vec3 sunLightAt(vec3 worldPosition, vec3 normal, out vec3 toSun) {
    toSun = sun.direction;
    return sun.color;
}
#endif

#ifndef SCENE_EXTRA_LIGHT
vec3 extraLight(vec3 worldPosition, vec3 normal, vec3 diffuseColor, vec3 sunLight, vec3 toSun) {
    return vec3(0.0);
}
#endif

#ifndef SCENE_ALONG_VIEW
vec3 alongView(vec3 color, vec3 worldPosition) {
    return color;
}
#endif

void main() {
    vec3 n = shadingNormal(normalize(worldNormal), worldPosition);
    vec3 toViewer = normalize(cameraPosition - worldPosition);
    // A pass drawn smaller than the window is seen enlarged: its tiles are read finer than its
    // own pixels (tileDetail, half way to the window's), not blurred once by a coarser mip
    // level and again by the enlarging.
    vec3 albedo = textured ? texture(tiles, textureCoordinate(uv, worldPosition), tileDetail).rgb
                           : vec3(1.0);
    vec3 toSun;
    vec3 sunLight = sunLightAt(worldPosition, n, toSun);
    vec3 color = ambientTerm(sun.ambient, material.ambient * albedo)
               + diffuseTerm(sunLight, material.diffuse * albedo, n, toSun);
#if !MATTE
    // The deck's highlight is too faint to see: it is drawn with MATTE 1, without this term.
    color += specularTerm(sunLight, material.specular,
                          blinnPhongSpecular(n, toSun, toViewer, material.shininess * 4.0));
#endif
    color += extraLight(worldPosition, n, material.diffuse * albedo, sunLight, toSun);
    fragColor = vec4(alongView(color, worldPosition), 1.0);
}
