// Chapter 01 - ADS lighting
//
// Objects on a ground plane, lit per fragment by one point light with the ADS model: each
// object has a material from the classic published table, each term can be shown alone, and
// Phong (R.V) and Blinn-Phong (N.H) can be compared.
//
// Read with: docs/01_ads_lighting.md
// New in this chapter: everything - it is the first one: lighting.cpp (the terms and the
// materials; their GLSL twin lighting.glsl), lit_objects.cpp, object_uniforms.cpp, the shaders.

#include "chapters/01_ads_lighting/lit_objects.hpp"

namespace {

class AdsLighting final : public water::LitObjects {
  public:
    water::ChapterInfo info() const override {
        return {"01_ads_lighting",
                "01 ADS lighting",
                "Ambient + diffuse + specular (Phong) lighting from one point light, with "
                "material presets.",
                views(),
                {},
                {{}, "chapter 01 is the first chapter: there is no chapter before it"}};
    }
};

}  // namespace

int main(int argc, char** argv) {
    return water::run<AdsLighting>(argc, argv);
}
