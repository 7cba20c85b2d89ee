// The chapter's parameters as JSON, for the browser's panel (web/panel.js): the same names,
// values, defaults, ranges, choices and meanings as --list-params, one object each, in the
// order they were declared. Pure C++.
#pragma once

#include "common/core/params.hpp"

#include <string>

namespace water {

// [{"name": "light.intensity", "group": "light", "type": "float", "value": 1, "default": 1,
//   "min": 0, "max": 4, "meaning": "..."}, ...]. Types: float, int, bool, color (values
// [r, g, b]), choice (values the choice's name, with "choices": [...]). An int that must be a
// power of two has "powerOfTwo": true. "uniform" says whether the shaders read it.
std::string paramsJson(const Params& params);

// A JSON string literal of `text`: quoted, with quotes, backslashes and control characters
// escaped (the rest, UTF-8 included, as it is).
std::string jsonString(const std::string& text);

}  // namespace water
