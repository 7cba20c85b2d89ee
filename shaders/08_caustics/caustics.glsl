// Caustics: the GLSL twins of chapters/08_caustics/caustics.cpp (tested against it in
// tests/gl/test_parity_caustics.cpp). Areas are signed horizontal (x, z) areas, positive when
// the corners turn from +x towards +z.
#include "07_animated_water/underwater_light.glsl"

// The course paper's bands for an already-sampled noise value: (1 - |sin(2 pi n)|)^sharpness.
float lightBand(float noise, float sharpness) {
    float s = abs(sin(6.28318530718 * noise));
    return pow(max(1.0 - s, 0.0), sharpness);
}

// Where the bands' noise is looked up: the surface point's (x, z) times the frequency w.
vec2 bandLookupPosition(vec2 surfacePointXZ, float frequency) {
    return surfacePointXZ * frequency;
}

// min(colour + band * intensity * tint, 1)
vec3 addCaustics(vec3 color, float band, float intensity, vec3 tint) {
    return min(color + band * intensity * tint, vec3(1.0));
}

// Where the ray from point along direction meets the plane y = planeY (|direction.y| >= 1e-6).
vec3 projectToPlane(vec3 point, vec3 direction, float planeY) {
    float dy = direction.y;
    if (abs(dy) < 1e-6) {
        dy = dy < 0.0 ? -1e-6 : 1e-6;
    }
    return point + direction * ((planeY - point.y) / dy);
}

// Where the sunlight through a surface point with this normal lands on the floor y = floorY.
vec3 causticLandingPoint(vec3 surfacePoint, vec3 normal, vec3 toSun, float iorWater,
                         float floorY) {
    return projectToPlane(surfacePoint, refractedSunDirection(toSun, normal, iorWater), floorY);
}

// The y component of the cross product of two (x, z) vectors: positive from +x towards +z.
float horizontalCross(vec2 u, vec2 v) {
    return u.x * v.y - u.y * v.x;
}

float horizontalTriangleArea(vec3 a, vec3 b, vec3 c) {
    return 0.5 * horizontalCross(b.xz - a.xz, c.xz - a.xz);
}

// Half the cross product of the diagonals.
float horizontalQuadArea(vec3 a, vec3 b, vec3 c, vec3 d) {
    return 0.5 * horizontalCross(c.xz - a.xz, d.xz - b.xz);
}

// |edgeU x edgeV|, e.g. of dFdx(p.xz) and dFdy(p.xz).
float parallelogramArea(vec2 edgeU, vec2 edgeV) {
    return abs(horizontalCross(edgeU, edgeV));
}

// |surfaceArea| / |landedArea|, capped at maxBrightness.
float causticBrightness(float surfaceArea, float landedArea, float maxBrightness) {
    float landed = abs(landedArea);
    float area = abs(surfaceArea);
    if (landed * maxBrightness <= area) {
        return maxBrightness;
    }
    return area / landed;
}

// The pool's net (chapters/08_caustics/caustics.hpp, CausticNet): the floor and the two walls the
// light travels towards, unfolded into one square around the floor.
struct CausticNet {
    float halfWidth;   // w
    float floorY;
    float wallHeight;  // from the floor to the top of the walls
    vec2 signs;        // the signs of the light's x and z travel
};

// The first point a ray from `point` along `direction` (down) meets: floor or lit wall.
vec3 firstPoolHit(CausticNet net, vec3 point, vec3 direction) {
    vec2 along = direction.xz * net.signs;
    vec2 at = point.xz * net.signs;
    float t = (net.floorY - point.y) / min(direction.y, -1e-6);
    for (int axis = 0; axis < 2; ++axis) {
        if (along[axis] > 1e-6) {
            t = min(t, (net.halfWidth - at[axis]) / along[axis]);
        }
    }
    return point + direction * max(t, 0.0);
}

// A point on the floor or on a lit wall as a point of the net, in metres.
vec2 netPoint(CausticNet net, vec3 poolPoint) {
    vec2 p = poolPoint.xz * net.signs;
    float height = max(poolPoint.y - net.floorY, 0.0);
    for (int axis = 0; axis < 2; ++axis) {
        if (p[axis] >= net.halfWidth - 1e-4) {
            p[axis] = net.halfWidth + height;
        }
    }
    return p;
}

float netSide(CausticNet net) {
    return 2.0 * net.halfWidth + net.wallHeight;
}

// [0, 1]^2 over the net's square.
vec2 netTextureCoordinate(CausticNet net, vec3 poolPoint) {
    return (netPoint(net, poolPoint) + net.halfWidth) / netSide(net);
}

// (n . -d) / -d.y: what the net holds where flat water's light lands on this surface.
float flatNetGathering(vec3 normal, vec3 direction) {
    return max(dot(normal, -direction), 0.0) / max(-direction.y, 1e-6);
}
