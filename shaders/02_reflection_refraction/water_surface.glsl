// What every water fragment shader of the course reads: where the fragment lies, the two
// textures of the passes, the camera. Included by water.frag and by each later chapter's steps.
#include "02_reflection_refraction/water.glsl"
#include "02_reflection_refraction/params.glsl"

in vec4 clipPosition;
in vec3 worldPosition;

uniform sampler2D reflectionTexture;
uniform sampler2D refractionTexture;
uniform vec3 cameraPosition;
// The camera's side of the surface: a uniform, or compiled in where a chapter makes its water
// in variants (CAMERA_BELOW 0 or 1, chapter 06 on).
#ifdef CAMERA_BELOW
const bool cameraBelow = CAMERA_BELOW != 0;
#else
uniform bool cameraBelow;
#endif

out vec4 fragColor;

// The steps of water.frag (its header says what each does), declared here so that a chapter's
// step may call another step that a chapter before it defines.
bool shownAsIs(out vec4 color);
vec3 surfaceNormal(vec2 xz);
bool shownAsDebug(vec3 n, out vec4 color);
vec3 seenInTheSurface(vec2 screen, vec3 n);
vec3 waterTint(vec3 n);
vec3 onTheSurface(vec3 color, vec3 n);
vec3 alongTheView(vec3 color);
