// Chapter 08 - Caustics, and the complete scene
//
// Caustics on what lies under the water - the course paper's light bands, and light gathered along
// refracted rays - and every technique of the course together, with a dive through the surface.
//
// Read with: docs/08_caustics.md
// Builds on: chapter 07 (the animated water, its light, its floating objects: AnimatedWater).
// New in this chapter: caustics.cpp (the bands, the area ratio), caustic_water.cpp,
// caustics.vert and caustics.frag (the photon pass), scene.frag.

#include "chapters/08_caustics/caustic_water.hpp"

namespace {

class Caustics final : public water::CausticWater {
  public:
    water::ChapterInfo info() const override {
        return {"08_caustics",
                "08 Caustics",
                "Caustics - the course paper's light bands and light gathered along refracted "
                "rays - and the complete scene, above and below.",
                views(),
                {},
                {{"caustics.model=bands", "caustics.intensity=0", "caustics.compare=off",
                  "shadows.sun=off"},
                 ""}};
    }

    void declare(water::Params& params) override {
        CausticWater::declare(params);
        // The complete scene's own choice, made by looking (docs/performance.md).
        params.setDefault("passes.reflectionScale", "0.4");
        params.setDefault("passes.refractionScale", "0.4");
    }
};

}  // namespace

int main(int argc, char** argv) {
    return water::run<Caustics>(argc, argv);
}
