// The photons' light on the pool's solids: what the photon pass (caustics.vert, caustics.frag)
// gathered on the pool's net, read back at a point of the floor or of a lit wall. Chapter 08's
// scene shader lights with it (its sunLightAt step); tests/gl/test_caustics_energy.cpp sums it.
#include "02_reflection_refraction/params.glsl"
#include "06_fresnel_fog/fog.glsl"
#include "06_fresnel_fog/params.glsl"
#include "07_animated_water/underwater_light.glsl"
#include "08_caustics/caustics.glsl"
#include "08_caustics/params.glsl"

uniform sampler2D causticsTexture;  // photons: the light gathered on the pool's net
uniform CausticNet net;

// Photons: whether this point is on the floor or on a wall the light travels towards, the
// surfaces the photon pass lands its light on.
bool onNet(vec3 p, vec3 n) {
    vec2 mirrored = p.xz * net.signs;
    bool floor = p.y <= net.floorY + 1e-3 && n.y > 0.99;
    bool wallX = mirrored.x >= net.halfWidth - 1e-3 && n.x * net.signs.x < -0.99;
    bool wallZ = mirrored.y >= net.halfWidth - 1e-3 && n.z * net.signs.y < -0.99;
    return floor || wallX || wallZ;
}

// Photons: the light of the flat surface at this point, times what the waves gathered where
// it lands against what flat water would (flatNetGathering), so that every ray's light is
// counted once: with caustics.intensity 1 the floor receives light * gathered, never less than
// none; a smaller intensity mixes towards the flat surface's even light.
vec3 photonSunLight(vec3 p, vec3 n, out vec3 toSun) {
    vec3 flatDown = refractedSunDirection(sun.direction, vec3(0.0, 1.0, 0.0), water.ior);
    toSun = -flatDown;
    vec3 sigma = clearWaterAbsorption() * underwater.absorption;
    vec3 light = sun.color * underwaterSunLight(sun.direction, vec3(0.0, 1.0, 0.0), water.ior,
                                                water.height - p.y, sigma);
    float gathered = texture(causticsTexture, netTextureCoordinate(net, p)).r;
    float ratio = gathered / max(flatNetGathering(n, flatDown), 1e-3);
    return light * caustics.tint * max(mix(1.0, ratio, caustics.intensity), 0.0);
}

