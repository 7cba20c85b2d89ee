// The sun under the moving water, at a point of the pool's solids: what chapter 07's scene
// shader lights with (its sunLightAt step), and chapter 08 with the bands.
#include "02_reflection_refraction/params.glsl"
#include "06_fresnel_fog/map_normals.glsl"
#include "06_fresnel_fog/params.glsl"
#include "07_animated_water/underwater_light.glsl"

// Through the waves: the light that reaches `point` entered where the refracted sun ray through
// it meets the surface - found on the flat plane, then bent by the waves' normal there, not the
// normal straight above the point - dimmed by (1 - F) at the entry, spread over a wider beam
// (refractedBeamWidening) and absorbed along the way. Times max(N.L, 0) with toSun, what the
// point receives. Above the water, the sun as it is.
vec3 refractedSunLight(vec3 point, out vec3 toSun) {
    toSun = sun.direction;
    if (point.y >= water.height) {
        return sun.color;
    }
    vec3 flatDown = refractedSunDirection(sun.direction, vec3(0.0, 1.0, 0.0), water.ior);
    vec3 entry = surfaceEntryPoint(point, flatDown, water.height);
    vec3 n = mapNormal(entry.xz);
    vec3 down = refractedSunDirection(sun.direction, n, water.ior);
    if (down == vec3(0.0)) {
        return vec3(0.0);
    }
    toSun = -down;
    vec3 sigma = clearWaterAbsorption() * underwater.absorption;
    return sun.color *
           underwaterSunLight(sun.direction, n, water.ior, water.height - point.y, sigma);
}
