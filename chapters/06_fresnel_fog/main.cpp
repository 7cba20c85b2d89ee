// Chapter 06 - Refraction distortion, Fresnel and fog
//
// The lookups move with the wave normal, the Fresnel weight of the view angle mixes the
// reflection and the refraction, and fog fades the air and the water, above and below.
//
// Read with: docs/06_fresnel_fog.md
// Builds on: chapter 05 (the lit waves: LitWaves).
// New in this chapter: optics.cpp and fog.cpp (their GLSL twins optics.glsl and fog.glsl),
// optical_water.cpp (the height map, the models, the Fresnel plot), the shaders' steps.

#include "chapters/06_fresnel_fog/optical_water.hpp"

namespace {

class FresnelFog final : public water::OpticalWater {
  public:
    water::ChapterInfo info() const override {
        return {"06_fresnel_fog",
                "06 Fresnel and fog",
                "The lookups wobble with the waves, Fresnel mixes reflection and refraction by "
                "the view angle, and fog hides the horizon, above and below.",
                views(),
                {},
                {{"fresnel.model=constant", "distortion.strength=0", "fog.model=off",
                  "underwater.model=off", "fresnel.plot=off", "normals.strength=4"},
                 ""}};
    }
};

}  // namespace

int main(int argc, char** argv) {
    return water::run<FresnelFog>(argc, argv);
}
