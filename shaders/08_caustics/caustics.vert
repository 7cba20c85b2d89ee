#version 330 core
// The photon caustics pass: each vertex of a grid over the water surface, lifted to the
// surface's height, sends its sunlight along the ray refracted by the surface's normal there
// down to the floor; the vertex lands where that ray first meets the floor or a wall, drawn into
// the net of the pool (the floor and the two walls the light goes towards, unfolded around the
// floor: CausticNet in caustics.glsl). A cell that lands smaller than it was gathers light.
layout(location = 0) in vec3 inPosition;

#include "02_reflection_refraction/params.glsl"
#include "04_sine_waves/params.glsl"
#include "06_fresnel_fog/map_normals.glsl"
#include "08_caustics/caustics.glsl"
#include "08_caustics/params.glsl"
#include "08_caustics/sun_shadows.glsl"

uniform CausticNet net;

out vec2 surfaceXZ;  // where on the surface this light came in (its cell's own area)
out float blocked;   // 1 where something stands in the light's way

void main() {
    vec2 xz = inPosition.xz;
    float value = textureLod(heightMap, xz / field.poolWidth + 0.5, 0.0).r;  // at this time
    vec3 surface = vec3(xz.x, water.height + waves.height * (value - heightMean), xz.y);
    vec3 n = mapNormal(xz);
    vec3 down = refractedSunDirection(sun.direction, n, water.ior);
    vec3 landed = firstPoolHit(net, surface, down);

    // In the light's way: a solid between the sun and the surface, or between the surface and
    // where the light lands (the sun's shadow maps).
    blocked = caustics.shadows ? 1.0 - visibleIn(shadowAbove, shadowAboveMatrix, surface) *
                                           visibleIn(shadowBelow, shadowBelowMatrix, landed)
                               : 0.0;
    surfaceXZ = xz;
    gl_Position = vec4(netTextureCoordinate(net, landed) * 2.0 - 1.0, 0.0, 1.0);
}
