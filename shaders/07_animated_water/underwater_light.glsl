// Sunlight under the water: the GLSL twins of chapters/07_animated_water/underwater_light.cpp
// (tested against it in tests/gl/test_parity_underwater_light.cpp). toSun points towards the sun, normal up out
// of the water, refracted directions the way the light travels (down).
#include "06_fresnel_fog/optics.glsl"
#include "06_fresnel_fog/fog.glsl"

// -direction.y (the cosine from straight down for a unit direction), kept at least 1e-4.
float downwardCosine(vec3 direction) {
    return max(-direction.y, 1e-4);
}

// refract(-toSun, normal, 1 / iorWater); zero when the sun is behind the surface.
vec3 refractedSunDirection(vec3 toSun, vec3 normal, float iorWater) {
    if (dot(toSun, normal) <= 0.0) {
        return vec3(0.0);
    }
    return refractDirection(-toSun, normal, 1.0 / iorWater);
}

// 1 - F (exact Fresnel) for the sunlight entering; 0 when the sun is behind the surface.
float sunTransmittance(vec3 toSun, vec3 normal, float iorWater) {
    float cosTheta = dot(toSun, normal);
    if (cosTheta <= 0.0) {
        return 0.0;
    }
    return 1.0 - exactFresnel(cosTheta, 1.0, iorWater);
}

// depth / -direction.y: the path from the surface to a point `depth` below it.
float waterPathLength(vec3 refractedDirection, float depth) {
    return depth / downwardCosine(refractedDirection);
}

// Where on a flat surface at surfaceHeight the refracted sun ray through `point` came in.
vec3 surfaceEntryPoint(vec3 point, vec3 refractedDirection, float surfaceHeight) {
    return point - refractedDirection * ((surfaceHeight - point.y) /
                                         downwardCosine(refractedDirection));
}

// cos theta_t / cos theta_i: how much wider the beam is after it bent; 0 with the sun behind.
float refractedBeamWidening(vec3 toSun, vec3 normal, float iorWater) {
    float cosI = dot(toSun, normal);
    if (cosI <= 0.0) {
        return 0.0;
    }
    float cosT = -dot(refractedSunDirection(toSun, normal, iorWater), normal);
    return cosT / cosI;
}

// (1 - F) / widening * exp(-sigma L) for unit sunlight at `depth` below the surface: the light
// across the refracted beam (times N.L with the refracted direction: what a surface receives).
vec3 underwaterSunLight(vec3 toSun, vec3 normal, float iorWater, float depth, vec3 sigma) {
    float widening = refractedBeamWidening(toSun, normal, iorWater);
    if (widening <= 0.0) {
        return vec3(0.0);
    }
    vec3 refracted = refractedSunDirection(toSun, normal, iorWater);
    return sunTransmittance(toSun, normal, iorWater) / widening *
           beerLambertTransmittance(sigma, waterPathLength(refracted, depth));
}
