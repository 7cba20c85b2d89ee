// The pool world's parameters as uniforms (PoolWater::declare): each `--set` name (water.height,
// sun.color, ...) is a member of one of these structs.

struct WaterParams {
    float height;        // y of the plane
    float reflectivity;  // share of the reflection in the mix (Fresnel replaces it in chapter 06)
    vec3 tint;
    float tintStrength;
    // The index of refraction: chapter 06's water.ior. A struct cannot grow in a later chapter
    // and must be the same in every stage of a program, so its place is here; the chapters
    // before 06 have no such parameter and never read it.
    float ior;
};
uniform WaterParams water;

struct SunParams {
    vec3 direction;  // towards the sun (set by the program, not a parameter)
    vec3 color;
    vec3 ambient;    // I_global
};
uniform SunParams sun;
