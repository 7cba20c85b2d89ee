// What the air and the water between the eye and a point do to its colour: the course paper's fog in
// the air (fog.*), a denser fog or per-channel Beer-Lambert absorption in the water
// (underwater.*). Included by this chapter's scene, sky and water shaders.
#include "02_reflection_refraction/params.glsl"
#include "06_fresnel_fog/fog.glsl"
#include "06_fresnel_fog/params.glsl"

// The models are compiled in: the chapter passes FOG_MODEL and UNDERWATER_MODEL as defines
// (fog.model, underwater.model), so the branches below on these constants are folded away and
// a pixel pays only for the chosen model.
#ifndef FOG_MODEL
#define FOG_MODEL 3
#endif
#ifndef UNDERWATER_MODEL
#define UNDERWATER_MODEL 2
#endif
const int fogModel = FOG_MODEL;
const int underwaterModel = UNDERWATER_MODEL;

// `color` seen through `distance` metres of air (inWater false) or of water.
vec3 throughMedium(vec3 color, float distance, bool inWater) {
    if (inWater) {
        if (underwaterModel == 1) {
            return mix(underwater.fogColor, color, expFog(distance, underwater.fogDensity));
        }
        if (underwaterModel == 2) {
            // Each channel keeps exp(-sigma d) of its light; the rest is replaced by the light
            // the water scatters towards the eye: red goes first.
            vec3 kept = beerLambertTransmittance(clearWaterAbsorption() * underwater.absorption,
                                                 distance);
            return color * kept + underwater.fogColor * (1.0 - kept);
        }
        return color;
    }
    float visible = 1.0;
    if (fogModel == 1) {
        visible = linearFog(distance, fog.start, fog.end);
    } else if (fogModel == 2) {
        visible = expFog(distance, fog.density);
    } else if (fogModel == 3) {
        visible = exp2Fog(distance, fog.density);
    }
    return fogModel == 0 ? color : mix(fog.color, color, visible);
}

// The length of the part of the segment from `eye` to `point` that lies beyond the water plane
// (on the side opposite the eye): what a ray seen in the reflection or the refraction texture
// travels after it met the surface.
float beyondSurface(vec3 eye, vec3 point) {
    float d = distance(eye, point);
    float across = point.y - eye.y;
    if (abs(across) < 1e-6) {
        return d;
    }
    float f = clamp((water.height - eye.y) / across, 0.0, 1.0);
    return d * (1.0 - f);
}
