#version 330 core
// The pool's solids seen through air and water: fog along the view, and the course paper's textbook
// distortion of the floor as an alternative to the projective one. This chapter's steps first,
// then chapter 02's scene (02_reflection_refraction/scene.frag lists the steps).
#include "02_reflection_refraction/scene_surface.glsl"
#ifndef DISTORTION_TEXTBOOK
#define DISTORTION_TEXTBOOK 0  // distortion.model=textbook, compiled in only when chosen
#endif
#include "06_fresnel_fog/map_normals.glsl"
#include "06_fresnel_fog/atmosphere.glsl"

// distortion.model=textbook: from above, the floor's texture coordinates move with the normal
// of the water straight above it, in the refraction pass (what the camera sees through water).
#ifndef SCENE_TEXTURE_COORDINATE
#define SCENE_TEXTURE_COORDINATE
vec2 textureCoordinate(vec2 uv, vec3 worldPosition) {
#if DISTORTION_TEXTBOOK && WATER_SIDE
    if (pass == 1 && !cameraBelow) {
        vec3 n = mapNormal(worldPosition.xz);
        return uv + n.xz * distortion.strength * 20.0;
    }
#endif
    return uv;
}
#endif

// distortion.model=textbook: below water, the floor's lighting normal follows the waves.
#ifndef SCENE_SHADING_NORMAL
#define SCENE_SHADING_NORMAL
vec3 shadingNormal(vec3 normal, vec3 worldPosition) {
#if DISTORTION_TEXTBOOK && WATER_SIDE
    if (cameraBelow && worldPosition.y <= water.height) {
        vec3 n = mapNormal(worldPosition.xz);
        return normalize(normal + vec3(n.x, 0.0, n.z) * 4.0);
    }
#endif
    return normal;
}
#endif

// The camera's own view (pass 2): the whole way in the camera's medium. The reflection and
// the refraction (passes 0 and 1): only the part beyond the surface, in the medium there; the
// water shader adds the part from the camera to the surface.
// The medium is the side the pass looks at (WATER_SIDE): compiled in.
#ifndef SCENE_ALONG_VIEW
#define SCENE_ALONG_VIEW
vec3 alongView(vec3 color, vec3 worldPosition) {
    float d = pass == 2 ? distance(cameraPosition, worldPosition)
                        : beyondSurface(cameraPosition, worldPosition);
    return throughMedium(color, d, WATER_SIDE != 0);
}
#endif

#include "02_reflection_refraction/scene.frag"
