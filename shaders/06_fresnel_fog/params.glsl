// The optics' parameters as uniforms (OpticalWater::declare): each `--set` name (fresnel.model,
// fog.density, ...) is a member of one of these structs. water.ior is a member of the pool's
// WaterParams (02_reflection_refraction/params.glsl).

struct DistortionParams {
    int model;       // 0 projective (the lookups move with the normal), 1 textbook (the floor's)
    float strength;  // how far the lookups move, in screen widths per unit of tilt
    bool fade;       // no offset where the refraction shows something in front of the surface
};
uniform DistortionParams distortion;

struct FresnelParams {
    int model;  // 0 schlick, 1 exact, 2 constant (water.reflectivity), 3 textbook
    int view;   // 0 shaded, 1 the weight F as grey
};
uniform FresnelParams fresnel;

struct FogParams {
    int model;        // 0 off, 1 linear, 2 exp, 3 exp2: air along the view
    vec3 color;       // the course paper's light purple
    float start;      // linear: no fog before this distance (metres)
    float end;        // linear: all fog from this distance
    float density;    // exp, exp2: per metre
    float skyHeight;  // the sky fades into the fog below this height of a view direction
};
uniform FogParams fog;

struct UnderwaterParams {
    int model;         // 0 off, 1 fog (exp), 2 beerLambert (per channel)
    vec3 fogColor;     // the colour the water scatters back (both models fade into it)
    float fogDensity;  // fog: per metre
    float absorption;  // beerLambert: times clear water's sigma (Pope & Fry 1997)
};
uniform UnderwaterParams underwater;
