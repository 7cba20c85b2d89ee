// The caustics' parameters as uniforms (CausticWater::declare): each `--set` name
// (caustics.model, ...) is a member of this struct.

struct CausticsParams {
    int model;         // 0 bands (the course paper's), 1 photons (refracted-light caustics)
    float frequency;   // w: the bands' lookup is at w times the surface point
    float sharpness;   // the course paper's "strength": larger = thinner bands
    float intensity;   // how much light a band, or the photons' gathering, adds
    vec3 tint;
    bool shadows;      // the floating objects block the photons
};
uniform CausticsParams caustics;
