// What the pool's solids' fragment shader reads (scene.frag, and a later chapter's steps of
// it): the point, its normal and texture coordinate, its material, the pass and the camera.
#ifndef MATTE
#define MATTE 0  // 1: no specular term (PoolScene draws the matte parts with this variant)
#endif
#ifndef WATER_SIDE
#define WATER_SIDE 0  // 1 in a pass that looks at what lies under the water (PoolWater)
#endif
#include "01_ads_lighting/lighting.glsl"
#include "02_reflection_refraction/params.glsl"

in vec3 worldPosition;
in vec3 worldNormal;
in vec2 uv;

struct MaterialParams {
    vec3 ambient;
    vec3 diffuse;
    vec3 specular;
    float shininess;
};
uniform MaterialParams material;
uniform bool textured;
uniform sampler2D tiles;
uniform float tileDetail;  // the tiles' mip bias, 0.5 log2(pass scale): PoolWater::tileDetail
uniform vec3 cameraPosition;  // the eye of this pass (mirrored in the reflection)
uniform int pass;
uniform bool cameraBelow;

out vec4 fragColor;

// The steps of scene.frag (its header says what each does), declared here so that a chapter's
// step may call another step that a chapter before it defines.
vec2 textureCoordinate(vec2 uv, vec3 worldPosition);
vec3 shadingNormal(vec3 normal, vec3 worldPosition);
vec3 sunLightAt(vec3 worldPosition, vec3 normal, out vec3 toSun);
vec3 extraLight(vec3 worldPosition, vec3 normal, vec3 diffuseColor, vec3 sunLight, vec3 toSun);
vec3 alongView(vec3 color, vec3 worldPosition);
