// The chapter's parameters as uniforms: each `--set` name (water.height, noise.slice, ...) is
// a member of one of these structs. Included by every stage that reads them.

struct WaterParams {
    float height;        // y of the plane
    float reflectivity;  // share of the reflection in the mix (Fresnel replaces it in chapter 06)
    vec3 tint;
    float tintStrength;
};
uniform WaterParams water;

struct SunParams {
    vec3 direction;  // towards the sun (set by the program, not a parameter)
    vec3 color;
    vec3 ambient;    // I_global
};
uniform SunParams sun;

struct NoiseParams {
    float slice;    // which z slice is shown, 0..1 through the volume (the program turns it
                    // into sliceCoordinate, the centre of that slice's texels)
    float onWater;  // how strongly the turbulence modulates the water's brightness
    float tiles;    // how often the volume repeats across the pool
};
uniform NoiseParams noise;
