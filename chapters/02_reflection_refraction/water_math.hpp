// Math for planar water: mirror matrices, clip planes and the projective
// texture coordinates used to sample the reflection / refraction textures.
//
// A planar-reflection water renderer draws the scene three times per frame:
//  1. reflection pass: the scene seen through the mirror, i.e. drawn with
//     reflectedView(view, h), clipped with clipPlaneAbove(h, offset) so that
//     only what lies above the water is mirrored, into a texture;
//  2. refraction pass: the scene with the ordinary view, clipped with
//     clipPlaneBelow(h, offset), into a texture;
//  3. main pass: the scene and then the water surface, whose fragment shader
//     samples both textures at projectedTexCoord(proj * view, fragment).
#pragma once

#include <glm/glm.hpp>

namespace water {

// Affine mirror across the horizontal plane y = waterHeight:
// (x, y, z) -> (x, 2h - y, z). Directions (w = 0) get only the y flip,
// points (w = 1) also the 2h translation. It is its own inverse and has
// determinant -1.
glm::mat4 reflectionMatrix(float waterHeight);

// Mirror across the general plane dot(n, x) + d = 0 with plane = (n, d):
//   x' = x - 2 (dot(n, x) + d) n  =  (I - 2 n n^T) x - 2 d n.
// n should be unit length; a non-unit n is accepted and the plane is
// rescaled by 1 / |n| first (this does not change the plane).
// Throws std::invalid_argument if n is (nearly) zero or not finite.
// reflectionMatrix(glm::vec4(0, 1, 0, -h)) == reflectionMatrix(h).
glm::mat4 reflectionMatrix(glm::vec4 plane);

// View matrix of the mirrored camera: view * reflectionMatrix(waterHeight).
// World points are first mirrored, then seen by the unchanged camera, so the
// result is correct for any camera orientation, including roll (unlike the
// common "move the camera below the water and negate its pitch" trick, which
// assumes the camera's up vector is in a vertical plane).
//
// The matrix contains a reflection (determinant -1), so it flips handedness:
// triangles that are counter-clockwise on screen in the normal pass are
// clockwise in the reflection pass. The reflection pass must therefore flip
// the front-face winding (glFrontFace(GL_CW), or cull GL_FRONT instead of
// GL_BACK) and restore it afterwards.
glm::mat4 reflectedView(const glm::mat4& view, float waterHeight);

// Mirror image of a point across y = waterHeight: (x, 2h - y, z).
glm::vec3 mirrorPoint(glm::vec3 p, float waterHeight);

// Clip planes for gl_ClipDistance[0] = dot(plane, vec4(worldPos, 1)):
// the fragment is kept where the distance is >= 0.
//
// The offset is an overlap, not a gap. Each pass keeps a band of `offset`
// beyond the flat water plane: the reflection pass keeps y >= h - offset and
// the refraction pass keeps y <= h + offset. When the drawn surface is
// displaced by waves (or the sampling coordinate is distorted by normal
// maps), the fragment may look up geometry slightly on the "wrong" side of
// the flat plane; without the overlap it would find the clear colour there
// and a visible seam would appear where objects cross the surface. Use an
// offset of at least the wave amplitude. offset = 0 gives the exact plane;
// a negative offset would shrink the kept regions and is not useful.
//
// clipPlaneAbove(h, o) = (0,  1, 0, o - h): distance y - (h - o).
// clipPlaneBelow(h, o) = (0, -1, 0, h + o): distance (h + o) - y.
glm::vec4 clipPlaneAbove(float waterHeight, float offset);
glm::vec4 clipPlaneBelow(float waterHeight, float offset);

// The signed distance that the vertex shaders write to gl_ClipDistance[0] (clipDistance in
// shaders/02_reflection_refraction/water.glsl): dot(plane, (worldPos, 1)), >= 0 on the kept side.
float clipDistance(glm::vec4 plane, glm::vec3 worldPos);

// Screen-space texture coordinate of a world point: clip = viewProj * (p, 1),
// ndc = clip.xy / clip.w, result = ndc * 0.5 + 0.5 (so (0,0) is the
// bottom-left of the viewport and (1,1) the top-right, matching GL texture
// coordinates of a texture rendered at the size of the viewport). This is
// what the water fragment shader computes from the clip-space position it
// receives from the vertex shader. The point must be in front of the camera
// (clip.w > 0); otherwise the result is meaningless.
//
// The same coordinate is used for BOTH the refraction and the reflection
// texture, computed with the main camera's proj * view. For the reflection
// texture this works because the reflection pass drew every world point q
// at the screen position of its mirror image, proj * view * mirror(q): the
// camera itself was not moved. The mirror image of the scene is seen through
// the water surface point p along the same eye ray as p itself, so the
// reflection texel under p's screen position is exactly what the mirror
// shows at p, with no flip of v. (Only the "negated pitch" camera needs to
// sample at (u, 1 - v), and that is exact only without roll.)
glm::vec2 projectedTexCoord(const glm::mat4& viewProj, glm::vec3 worldPos);

// True when the camera is strictly below the water plane (y < h). A camera
// exactly on the plane counts as above.
bool cameraBelowWater(glm::vec3 cameraPos, float waterHeight);

// A rectangle of pixels, from the bottom-left corner as glViewport and glScissor take it.
struct PixelRect {
    int x = 0;
    int y = 0;
    int width = 0;
    int height = 0;
};

// The pixels that the water surface (x and z in [-halfWidth, halfWidth] at y = waterHeight)
// covers in a viewport of width x height, grown by `margin` pixels on each side and kept
// inside the viewport. The reflection and refraction textures are only ever sampled there,
// so their passes need not draw the rest (glScissor). The part of the surface behind the
// camera is cut away first (it has no projection); what remains may still reach past the
// viewport's edges and is clamped. An empty rect (width or height 0) means the surface is
// not on screen.
PixelRect waterScreenRect(const glm::mat4& viewProj, float halfWidth, float waterHeight, int width,
                          int height, int margin);

// The smallest rectangle that holds both; an empty one (width or height 0) adds nothing. For a
// surface displaced by waves: the union of its rectangles at the lowest and highest height.
PixelRect unionRect(const PixelRect& a, const PixelRect& b);

}  // namespace water
