// Caustics on the pool floor, two ways. The C++ twin of shaders/08_caustics/caustics.glsl (tested
// against it in tests/gl/test_parity_caustics.cpp); chapter 08 teaches both.
//
// 1. The course paper's light bands: a noise value n looked up at a point turned into bright lines,
//      lightBand(n) = (1 - |sin(2 pi n)|)^sharpness,
//    bright (1) where n is a multiple of 1/2, dark in between. They only look like caustics:
//    nothing in them follows from the shape of the surface.
//
// 2. Refracted-light caustics: light falling on a small patch of the surface leaves it along
//    the refracted sun direction of each of its corners and lands on the floor on a patch of
//    another size. The energy is the same, so the floor is brighter where the patch shrank:
//      brightness = (patch area on the surface, seen from above) / (patch area on the floor).
//    Each cell carries the flux of its own surface area, so the total over the floor equals the
//    light that entered, however the waves focus it (tests/unit/test_caustics.cpp).
//
// Areas here are areas in the horizontal (x, z) plane, signed: positive when the corners a, b,
// c (, d) turn from +x towards +z, as the corners (0,0), (1,0), (1,1), (0,1) do. A cell whose
// landed area has the opposite sign from its surface area has folded over (the rays crossed).
#pragma once

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <array>

namespace water {

// The course paper's constants: the lookup frequency w = 8 and the band sharpness ("strength") 4.
constexpr float kPaperBandFrequency = 8.0f;
constexpr float kPaperBandSharpness = 4.0f;

// (1 - |sin(2 pi noise)|)^sharpness for an already-sampled noise value: 1 at noise 0 and 0.5,
// 0 at 0.25. A larger sharpness gives thinner bands (lightBandHalfMaxWidth).
float lightBand(float noise, float sharpness);

// The full width at half maximum of one band, in units of the noise value:
// asin(1 - 2^(-1/sharpness)) / pi. 1/6 at sharpness 1, 0.0509 at the course paper's 4, 0.0264 at 8.
float lightBandHalfMaxWidth(float sharpness);

// Where the noise is looked up for the bands: the surface point's (x, z), the point where the
// refracted sun ray through the shaded point came in (surfaceEntryPoint in
// underwater_light.hpp), scaled by the frequency w, in the units of the chapter's noise lookup.
// w = 8 gives eight times as many bands per unit of that lookup as the noise has features.
glm::vec2 bandLookupPosition(glm::vec2 surfacePointXZ, float frequency);

// The bands added to a lit colour with a tint: min(colour + band * intensity * tint, 1), clamped
// so that bright bands on a bright floor do not overflow.
glm::vec3 addCaustics(glm::vec3 color, float band, float intensity, glm::vec3 tint);

// Where the ray from `point` along `direction` meets the horizontal plane y = planeY:
// point + direction (planeY - point.y) / direction.y. direction.y must not be 0 (for sunlight
// under the water it is < 0; a |direction.y| below 1e-6 is treated as 1e-6, keeping the sign).
glm::vec3 projectToPlane(glm::vec3 point, glm::vec3 direction, float planeY);

// Where the sunlight through the surface point with unit normal `normal` lands on the floor
// y = floorY: projectToPlane(surfacePoint, refractedSunDirection(toSun, normal, iorWater),
// floorY). What the per-cell caustics pass computes at each grid vertex.
glm::vec3 causticLandingPoint(glm::vec3 surfacePoint, glm::vec3 normal, glm::vec3 toSun,
                              float iorWater, float floorY);

// Signed horizontal areas (see above): of the triangle a b c, of the quad a b c d (exact for any
// simple quad, and for a non-planar one the area of its shadow on the x-z plane: half the cross
// product of its diagonals), and of the parallelogram spanned by two (x, z) edge vectors (for
// screen-space derivatives: |dFdx(p.xz) x dFdy(p.xz)|).
float horizontalTriangleArea(glm::vec3 a, glm::vec3 b, glm::vec3 c);
float horizontalQuadArea(glm::vec3 a, glm::vec3 b, glm::vec3 c, glm::vec3 d);
float parallelogramArea(glm::vec2 edgeU, glm::vec2 edgeV);

// surfaceArea / |landedArea|: 1 for a flat surface, above 1 where the light converges.
// At a focus the landed area goes to 0; the result is capped at maxBrightness (which loses
// the cell's flux above the cap: keep it high where energy matters).
float causticBrightness(float surfaceArea, float landedArea, float maxBrightness);

// One grid cell of the refracted-light caustics: its four corners on the surface, in order
// around it, and the refracted sun direction at each corner.
struct CausticCell {
    std::array<glm::vec3, 4> landed;  // the corners projected onto the floor
    float surfaceArea = 0.0f;         // signed horizontal area on the surface
    float landedArea = 0.0f;          // signed horizontal area on the floor
    float brightness = 0.0f;          // causticBrightness(|surfaceArea|, landedArea, cap)
};
CausticCell causticCell(const std::array<glm::vec3, 4>& surfaceCorners,
                        const std::array<glm::vec3, 4>& refractedDirections, float floorY,
                        float maxBrightness);

// Where the refracted light lands: on the floor or on one of the two walls it travels towards.
// The photon texture holds the three unfolded into one square, the box's net: the floor
// [-w, w]^2 in the middle, each lit wall folded down outwards from its bottom edge, so that the
// floor and a wall meet along their shared edge and a cell of light that lands across it stays
// whole. A light that travels towards +x and +z (the pool's sun shines from -x, -z) lights the
// walls at x = +w and z = +w; `signs` mirrors the other cases onto that one. The net is isometric:
// an area on it is the same area on the pool.
struct CausticNet {
    float halfWidth = 4.0f;  // w: the pool spans x, z in [-w, w]
    float floorY = -2.0f;
    float wallHeight = 2.4f;      // from the floor to the top of the walls
    glm::vec2 signs{1.0f, 1.0f};  // the signs of the light's x and z travel
};

// The net of a pool for light travelling along `direction` (its horizontal signs; 0 counts as +).
CausticNet causticNet(float halfWidth, float floorY, float wallHeight, glm::vec3 direction);

// The first point a ray from `point` (inside the pool) along `direction` (going down) meets: the
// floor, or the lit wall of x or of z, whichever comes first.
glm::vec3 firstPoolHit(const CausticNet& net, glm::vec3 point, glm::vec3 direction);

// A point on the floor or on a lit wall as a point of the net, in metres: the floor's (x, z)
// mirrored by the signs, a wall's height above the floor added beyond its bottom edge.
glm::vec2 netPoint(const CausticNet& net, glm::vec3 poolPoint);
// The same as a texture coordinate of the net's square, [0, 1]^2 over [-w, w + wallHeight]^2.
glm::vec2 netTextureCoordinate(const CausticNet& net, glm::vec3 poolPoint);
// The side of the net's square: 2w + wallHeight.
float netSide(const CausticNet& net);

// What the net's texture holds where light that would light flat water evenly lands on a surface
// with this inward normal: its flux per area against the flux per horizontal area it had at the
// surface, (n . -d) / -d.y for the refracted direction d: 1 on the floor, less on a wall the light
// grazes. A caustic is the texture's value against this.
float flatNetGathering(glm::vec3 normal, glm::vec3 direction);

}  // namespace water
