// The normals' and the water's lighting parameters as uniforms (LitWaves::declare): each `--set`
// name (normals.method, lighting.specular, ...) is a member of one of these structs.

struct NormalsParams {
    int method;        // 0 threePoint (the course paper's), 1 forward, 2 central, 3 analytic
    float step;        // epsilon, in texels of the height volume
    float strength;    // the height scale the normals see (1 = the heights as drawn)
    int view;          // 0 shaded, 1 the normal as a colour, 2 the angular error as heat
    float errorScale;  // degrees of error shown as the hottest colour
};
uniform NormalsParams normals;

struct LightingParams {
    float specular;   // k_s of the sun's glints
    float shininess;  // the Blinn-Phong exponent of the glints
    float diffuse;    // how much the water's own colour follows N.L (0 = chapter 04's flat tint)
};
uniform LightingParams lighting;
