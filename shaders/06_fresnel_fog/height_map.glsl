// The heights at the current time from the height map (06_fresnel_fog/height_map.frag): the
// same values as the volume at that time (05_wave_normals/height_normals.glsl reads the volume
// itself), with 2D fetches. From this chapter on the water, the solids' passes and the caustics
// read the surface through these. Include it after 05_wave_normals/height_normals.glsl and the
// `field` it describes (map_normals.glsl does).

uniform sampler2D heightMap;  // the volume's slice at the current time (GL_LINEAR, GL_REPEAT)

// The map's value at pool (x, z) (the volume spans field.poolWidth).
float mapValue(vec2 xz) {
    return texture(heightMap, xz / field.poolWidth + 0.5).r;
}

float mapHeight(vec2 xz) {
    return field.heightScale * (mapValue(xz) - field.mean);
}

// The normals of 05_wave_normals/height_normals.glsl, on the map.
vec3 mapThreePointNormal(vec2 xz, float stepTexels) {
    vec2 e = stepTexels * field.poolWidth / vec2(textureSize(heightMap, 0));
    float hA = mapHeight(xz + vec2(0.0, e.y));
    float hB = mapHeight(xz - e);
    float hC = mapHeight(xz + vec2(e.x, -e.y));
    return normalize(cross(vec3(e.x, hA - hB, 2.0 * e.y), vec3(2.0 * e.x, hC - hB, 0.0)));
}

vec3 mapForwardNormal(vec2 xz, float stepTexels) {
    vec2 e = stepTexels * field.poolWidth / vec2(textureSize(heightMap, 0));
    float h0 = mapHeight(xz);
    vec3 tangent = vec3(e.x, mapHeight(xz + vec2(e.x, 0.0)) - h0, 0.0);
    vec3 bitangent = vec3(0.0, mapHeight(xz + vec2(0.0, e.y)) - h0, e.y);
    return normalize(cross(bitangent, tangent));
}

vec3 mapCentralNormal(vec2 xz, float stepTexels) {
    vec2 e = stepTexels * field.poolWidth / vec2(textureSize(heightMap, 0));
    float slopeX = (mapHeight(xz + vec2(e.x, 0.0)) - mapHeight(xz - vec2(e.x, 0.0))) / (2.0 * e.x);
    float slopeZ = (mapHeight(xz + vec2(0.0, e.y)) - mapHeight(xz - vec2(0.0, e.y))) / (2.0 * e.y);
    return normalize(vec3(-slopeX, 1.0, -slopeZ));
}
