// A mistyped uniform must not fail silently. A parameter sets the uniform of its own name, and
// glUniform* ignores a name the program lacks, so a typo on either side leaves a uniform at 0
// or a slider that does nothing. Once the chapter's programs are linked and drawn with, this
// names each such uniform:
//   - a parameter sent to the shaders (uniform = true) whose name is a uniform of none of the
//     chapter's programs: active in none, and declared in none of their sources (a variant
//     may compile out the code that uses a uniform, and so the uniform);
//   - a member of a uniform struct declared in a params.glsl file (where every chapter declares
//     its parameters' uniforms) that a program drawn with uses (an active uniform its code
//     reads), but that no parameter and no code sets.
#pragma once

#include "common/core/params.hpp"
#include "common/gl/shader.hpp"

#include <set>
#include <string>
#include <vector>

namespace water {

// The uniforms a GLSL text declares as members of uniform structs, by their full names:
// "struct LightParams { float intensity; vec3 color; }; uniform LightParams light;" gives
// "light.intensity" and "light.color". Comments are skipped; a struct array gives its first
// element's members ("lights[0].color"), a member array its name ("light.weights").
std::vector<std::string> uniformStructMembers(const std::string& glsl);

class UniformCheck {
  public:
    // Whether the library holds programs (or programs drawn with) that were not checked yet.
    bool due(const ShaderLibrary& shaders) const;
    // Checks the library's programs; returns the warnings not given before, one line each.
    std::vector<std::string> check(const Params& params, const ShaderLibrary& shaders);

  private:
    static std::string stateOf(const ShaderLibrary& shaders);
    std::string checked_ = "0:";  // the state of an empty library
    std::set<std::string> warned_;
};

}  // namespace water
