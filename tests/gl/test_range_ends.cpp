// Every value in a parameter's range gives a finite image: the complete scene (chapter 08,
// which holds the parameters of chapters 02-08) and chapter 01 are rendered with each number
// parameter at both ends of its range, each switch both ways, each choice and the colours black
// and white, above and below the water, into a float target, and no pixel may be NaN or
// infinite. (On an 8-bit target a NaN becomes black and hides among real black pixels; the
// exact Fresnel equations once divided 0 by 0 at grazing incidence with water.ior = 1.)
#include "chapters/01_ads_lighting/lit_objects.hpp"
#include "chapters/08_caustics/caustic_water.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace {

// One frame's settings, as --set writes them.
using Case = std::vector<std::pair<std::string, std::string>>;

// The values at the ends of a parameter's range (every choice of a choice).
std::vector<std::string> ends(const water::Param& p) {
    auto number = [](double v) {
        char text[32];
        std::snprintf(text, sizeof text, "%.9g", v);
        return std::string(text);
    };
    switch (p.type) {
        case water::ParamType::Float:
        case water::ParamType::Int:
            return {number(p.min), number(p.max)};
        case water::ParamType::Bool:
            return {"on", "off"};
        case water::ParamType::Color:
            return {"0,0,0", "1,1,1"};
        case water::ParamType::Choice:
            return p.choices;
    }
    return {};
}

// Each model and the parameters its math reads: each model is also drawn with each of those at
// the ends of its range (water.ior = 1 is harmless with Schlick and was 0/0 with the exact
// equations).
const std::vector<std::pair<std::string, std::vector<std::string>>> kModels = {
    {"fresnel.model", {"water.ior", "water.reflectivity"}},
    {"normals.method", {"normals.step", "normals.strength"}},
    {"underwater.model", {"underwater.fogDensity", "underwater.absorption"}},
    {"fog.model", {"fog.density", "fog.start", "fog.end", "fog.skyHeight"}},
    {"distortion.model", {"distortion.strength"}},
    {"caustics.model",
     {"caustics.intensity", "caustics.sharpness", "caustics.frequency", "caustics.grid"}},
    {"float.model", {"float.damping", "animation.speed"}},
};

// Every parameter at each end of its range alone, then each model with the ends of what it
// reads.
std::vector<Case> rangeEnds(const water::Params& params) {
    std::vector<Case> cases;
    for (const water::Param& p : params.all()) {
        for (const std::string& value : ends(p)) {
            cases.push_back({{p.name, value}});
        }
    }
    for (const auto& [model, read] : kModels) {
        const water::Param* choice = params.find(model);
        if (choice == nullptr) {
            continue;
        }
        for (const std::string& value : choice->choices) {
            for (const std::string& name : read) {
                if (const water::Param* p = params.find(name)) {
                    for (const std::string& end : ends(*p)) {
                        cases.push_back({{model, value}, {name, end}});
                    }
                }
            }
        }
    }
    return cases;
}

struct Findings {
    std::size_t cases = 0;
    std::vector<std::string> faults;
};

// A chapter that draws one case a frame into a float target and looks at every pixel.
template <typename Base>
class RangeEnds final : public Base {
  public:
    RangeEnds(Findings& findings, std::string id, std::vector<Case> cases)
        : findings_(findings), id_(std::move(id)), cases_(std::move(cases)) {}

    // The chapter's own id: the run loop checks that its shader folder exists.
    water::ChapterInfo info() const override {
        return {id_,           "range ends", "every parameter at the ends of its range",
                Base::views(), {},           {{}, "a test"}};
    }
    void declare(water::Params& params) override {
        Base::declare(params);
        params_ = &params;
    }
    // The parameters as the command line left them: what every case starts from.
    void setup(water::SetupContext& context) override {
        Base::setup(context);
        for (const water::Param& p : params_->all()) {
            saved_.push_back({p.name, p.value()});
        }
        target_.emplace(GL_RGBA32F);
    }
    // Frame i shows case i - 1: every parameter as declared, then the case's one setting.
    void update(const water::Frame& frame) override {
        for (const auto& [name, value] : saved_) {
            params_->restore(name, value);
        }
        current_ = frame.index - 1;
        if (current_ >= 0 && current_ < static_cast<long>(cases_.size())) {
            for (const auto& [name, value] : cases_[static_cast<std::size_t>(current_)]) {
                params_->set(name, value);
            }
        }
        Base::update(frame);
    }
    void render(const water::Frame& frame, water::GpuTimer& timer) override {
        target_->resize(frame.width, frame.height);
        water::Frame inFloats = frame;
        inFloats.target = target_->id();
        inFloats.bindTarget();
        Base::render(inFloats, timer);
        std::vector<float> pixels(static_cast<std::size_t>(frame.width * frame.height) * 4);
        glBindFramebuffer(GL_READ_FRAMEBUFFER, target_->id());
        glReadPixels(0, 0, frame.width, frame.height, GL_RGBA, GL_FLOAT, pixels.data());
        int bad = 0;
        for (float v : pixels) {
            bad += std::isfinite(v) ? 0 : 1;
        }
        if (bad > 0 && current_ >= 0) {
            std::string settings;
            for (const auto& [name, value] : cases_[static_cast<std::size_t>(current_)]) {
                settings += "--set " + name + "=" + value + " ";
            }
            findings_.faults.push_back(settings + ": " + std::to_string(bad) +
                                       " channels not finite");
        }
        frame.bindTarget();
    }

  private:
    Findings& findings_;
    std::string id_;
    water::Params* params_ = nullptr;
    std::vector<Case> cases_;
    std::vector<std::pair<std::string, water::ParamValue>> saved_;
    long current_ = -1;
    std::optional<water::Framebuffer> target_;
};

// Runs the chapter `Base` headless with `sets` (--set NAME=VALUE, for every case), one frame a
// case.
template <typename Base>
Findings run(const std::string& id, const std::string& view, const std::vector<std::string>& sets) {
    Findings findings;
    // The cases from the parameters as the command line leaves them.
    std::vector<Case> cases;
    {
        RangeEnds<Base> chapter(findings, id, {});
        water::Params params;
        chapter.declare(params);
        for (const std::string& set : sets) {
            const std::size_t equals = set.find('=');
            params.set(set.substr(0, equals), set.substr(equals + 1));
        }
        cases = rangeEnds(params);
    }
    findings.cases = cases.size();
    // One frame more than there are cases: the first shows the chapter as the sets leave it.
    std::vector<std::string> args = {
        "range_ends", "--headless", "--size", "128x72",   "--time",
        "2",          "--view",     view,     "--frames", std::to_string(cases.size() + 1)};
    for (const std::string& set : sets) {
        args.push_back("--set");
        args.push_back(set);
    }
    std::vector<char*> argv;
    for (std::string& a : args) {
        argv.push_back(a.data());
    }
    const int status = water::runChapter(static_cast<int>(argv.size()), argv.data(), [&] {
        return std::make_unique<RangeEnds<Base>>(findings, id, cases);
    });
    REQUIRE(status == 0);
    return findings;
}

void check(const Findings& findings) {
    INFO("cases: " << findings.cases);
    CHECK(findings.cases > 0);
    for (const std::string& fault : findings.faults) {
        UNSCOPED_INFO(fault);
    }
    CHECK(findings.faults.empty());
}

// A small noise volume (64^3): a wave or noise setting builds it again, and whether a value gives a
// finite image does not depend on its size (noise.size's own ends are among the cases).
const std::vector<std::string> kSmallVolume = {"noise.size=64"};

}  // namespace

TEST_CASE("the complete scene gives a finite image at every range end, above", "[range]") {
    check(run<water::CausticWater>("08_caustics", "above", kSmallVolume));
}

TEST_CASE("the complete scene gives a finite image at every range end, below", "[range]") {
    check(run<water::CausticWater>("08_caustics", "below", kSmallVolume));
}

TEST_CASE("chapter 01 gives a finite image at every range end", "[range]") {
    check(run<water::LitObjects>("01_ads_lighting", "front", {}));
}
