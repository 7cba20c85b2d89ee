// The surface's normal from the height map, by chapter 05's method (NORMALS_METHOD): what the
// water, the solids' passes and the caustics of this chapter and the ones after it read.
#include "05_wave_normals/normals.glsl"
#include "06_fresnel_fog/height_map.glsl"

// The surface normal at xz from the map, world space, up (+y), by the method compiled in
// (chapter 05's volumeNormal, with 2D fetches).
vec3 mapNormal(vec2 xz) {
#if NORMALS_METHOD == 0
    return mapThreePointNormal(xz, normals.step);
#elif NORMALS_METHOD == 1
    return mapForwardNormal(xz, normals.step);
#elif NORMALS_METHOD == 2
    return mapCentralNormal(xz, normals.step);
#else
    return exactWaveNormal(xz);
#endif
}
