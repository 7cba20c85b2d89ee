#include "common/core/params.hpp"

#include "common/core/cli.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iomanip>
#include <limits>
#include <optional>
#include <sstream>
#include <type_traits>

namespace water {
namespace {

std::string formatNumber(double value) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.7g", value);
    return buffer;
}

std::string lower(std::string text) {
    std::transform(text.begin(), text.end(), text.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return text;
}

template <typename T, typename V>
Param makeParam(std::string name, std::string meaning, ParamType type, T* target, V value) {
    Param p;
    p.name = std::move(name);
    p.meaning = std::move(meaning);
    p.type = type;
    if constexpr (std::is_same_v<T, ChoiceTarget>) {
        p.target = *target;
    } else {
        p.target = target;
    }
    p.defaultValue = value;
    return p;
}

bool isPowerOfTwo(int v) {
    return v > 0 && (v & (v - 1)) == 0;
}

int hexDigit(char c) {
    if (c >= '0' && c <= '9') {
        return c - '0';
    }
    if (c >= 'a' && c <= 'f') {
        return c - 'a' + 10;
    }
    if (c >= 'A' && c <= 'F') {
        return c - 'A' + 10;
    }
    return -1;
}

// "#rrggbb" (six hex digits), or "r,g,b": three numbers in 0..1 (parseReal's grammar).
std::optional<glm::vec3> parseColor(const std::string& text) {
    glm::vec3 c(0.0f);
    if (!text.empty() && text[0] == '#') {
        if (text.size() != 7) {
            return std::nullopt;
        }
        for (std::size_t k = 0; k < 3; ++k) {
            const int high = hexDigit(text[1 + 2 * k]);
            const int low = hexDigit(text[2 + 2 * k]);
            if (high < 0 || low < 0) {
                return std::nullopt;
            }
            c[static_cast<int>(k)] = static_cast<float>(high * 16 + low) / 255.0f;
        }
        return c;
    }
    std::size_t start = 0;
    for (int k = 0; k < 3; ++k) {
        const std::size_t comma = k < 2 ? text.find(',', start) : text.size();
        if (comma == std::string::npos) {
            return std::nullopt;
        }
        const std::optional<double> v = parseReal(text.substr(start, comma - start));
        if (!v || *v < 0.0 || *v > 1.0) {
            return std::nullopt;
        }
        c[k] = static_cast<float>(*v);
        start = comma + 1;
    }
    return c;
}

// A real number that a float holds (beyond it, the cast would be undefined).
std::optional<float> parseFloat(const std::string& text) {
    const std::optional<double> v = parseReal(text);
    if (!v || std::fabs(*v) > static_cast<double>(std::numeric_limits<float>::max())) {
        return std::nullopt;
    }
    return static_cast<float>(*v);
}

}  // namespace

std::string Param::valueText() const {
    switch (type) {
        case ParamType::Float:
            return formatNumber(*std::get<float*>(target));
        case ParamType::Int:
            return std::to_string(*std::get<int*>(target));
        case ParamType::Bool:
            return *std::get<bool*>(target) ? "on" : "off";
        case ParamType::Color: {
            const glm::vec3 c = *std::get<glm::vec3*>(target);
            return formatNumber(c.r) + "," + formatNumber(c.g) + "," + formatNumber(c.b);
        }
        case ParamType::Choice:
            return choices.at(static_cast<std::size_t>(std::get<ChoiceTarget>(target).index()));
    }
    return {};
}

ParamValue Param::value() const {
    if (const auto* choice = std::get_if<ChoiceTarget>(&target)) {
        return ParamValue(choice->index());
    }
    return std::visit(
        [](const auto& member) -> ParamValue {
            if constexpr (std::is_pointer_v<std::decay_t<decltype(member)>>) {
                return ParamValue(*member);
            } else {
                return ParamValue(member.index());
            }
        },
        target);
}

std::string Param::rangeText() const {
    switch (type) {
        case ParamType::Float:
            return formatNumber(min) + ".." + formatNumber(max);
        case ParamType::Int:
            return formatNumber(min) + ".." + formatNumber(max) +
                   (powerOfTwo ? " (power of two)" : "");
        case ParamType::Bool:
            return "on|off";
        case ParamType::Color:
            return "R,G,B in 0..1";
        case ParamType::Choice: {
            std::string text;
            for (const std::string& c : choices) {
                text += (text.empty() ? "" : "|") + c;
            }
            return text;
        }
    }
    return {};
}

Param& Params::add(Param param) {
    if (find(param.name) != nullptr) {
        throw std::logic_error("parameter declared twice: " + param.name);
    }
    params_.push_back(std::move(param));
    return params_.back();
}

Param& Params::addFloat(std::string name, float* value, float defaultValue, float min, float max,
                        std::string meaning) {
    *value = defaultValue;
    Param p = makeParam(std::move(name), std::move(meaning), ParamType::Float, value, defaultValue);
    p.min = min;
    p.max = max;
    return add(std::move(p));
}

Param& Params::addInt(std::string name, int* value, int defaultValue, int min, int max,
                      std::string meaning) {
    *value = defaultValue;
    Param p = makeParam(std::move(name), std::move(meaning), ParamType::Int, value, defaultValue);
    p.min = min;
    p.max = max;
    return add(std::move(p));
}

Param& Params::addPowerOfTwo(std::string name, int* value, int defaultValue, int min, int max,
                             std::string meaning) {
    Param& p = addInt(std::move(name), value, defaultValue, min, max, std::move(meaning));
    p.powerOfTwo = true;
    return p;
}

Param& Params::addBool(std::string name, bool* value, bool defaultValue, std::string meaning) {
    *value = defaultValue;
    return add(
        makeParam(std::move(name), std::move(meaning), ParamType::Bool, value, defaultValue));
}

Param& Params::addColor(std::string name, glm::vec3* value, glm::vec3 defaultValue,
                        std::string meaning) {
    *value = defaultValue;
    return add(
        makeParam(std::move(name), std::move(meaning), ParamType::Color, value, defaultValue));
}

Param& Params::addChoiceTarget(std::string name, ChoiceTarget target,
                               std::vector<std::string> choices, int defaultIndex,
                               std::string meaning) {
    target.select(defaultIndex);
    Param p =
        makeParam(std::move(name), std::move(meaning), ParamType::Choice, &target, defaultIndex);
    p.choices = std::move(choices);
    return add(std::move(p));
}

const Param* Params::find(const std::string& name) const {
    for (const Param& p : params_) {
        if (p.name == name) {
            return &p;
        }
    }
    return nullptr;
}

void Params::set(const std::string& name, const std::string& text) {
    const Param* found = find(name);
    if (found == nullptr) {
        std::string names;
        for (const Param& p : params_) {
            names += (names.empty() ? "" : ", ") + p.name;
        }
        throw ParamError("unknown parameter '" + printable(name) +
                         "'; this chapter has: " + (names.empty() ? "(none)" : names));
    }
    const Param& p = *found;
    const std::string bad = "bad value '" + printable(text) + "' for " + p.name + ": expected ";
    switch (p.type) {
        case ParamType::Float: {
            // Compared as floats: the range ends were given as floats (0.1f is not 0.1).
            const std::optional<float> v = parseFloat(text);
            if (!v || *v < static_cast<float>(p.min) || *v > static_cast<float>(p.max)) {
                throw ParamError(bad + "a number in " + p.rangeText());
            }
            *std::get<float*>(p.target) = *v;
            break;
        }
        case ParamType::Int: {
            const std::optional<long long> v = parseWhole(text);
            if (!v || static_cast<double>(*v) < p.min || static_cast<double>(*v) > p.max ||
                (p.powerOfTwo && !isPowerOfTwo(static_cast<int>(*v)))) {
                throw ParamError(bad + "a whole number in " + p.rangeText());
            }
            *std::get<int*>(p.target) = static_cast<int>(*v);
            break;
        }
        case ParamType::Bool: {
            const std::string v = lower(text);
            if (v == "on" || v == "true" || v == "1" || v == "yes") {
                *std::get<bool*>(p.target) = true;
            } else if (v == "off" || v == "false" || v == "0" || v == "no") {
                *std::get<bool*>(p.target) = false;
            } else {
                throw ParamError(bad + "on or off");
            }
            break;
        }
        case ParamType::Color: {
            const std::optional<glm::vec3> c = parseColor(text);
            if (!c) {
                throw ParamError(bad +
                                 "a colour #rrggbb (six hex digits), or R,G,B with each in "
                                 "0..1");
            }
            *std::get<glm::vec3*>(p.target) = *c;
            break;
        }
        case ParamType::Choice: {
            // Case does not matter: "threepoint" picks "threePoint".
            const auto it =
                std::find_if(p.choices.begin(), p.choices.end(),
                             [&](const std::string& c) { return lower(c) == lower(text); });
            if (it == p.choices.end()) {
                throw ParamError(bad + "one of " + p.rangeText());
            }
            std::get<ChoiceTarget>(p.target).select(static_cast<int>(it - p.choices.begin()));
            break;
        }
    }
    if (p.onChange) {
        p.onChange();
    }
    touch();
}

void Params::setDefault(const std::string& name, const std::string& text) {
    set(name, text);
    for (Param& p : params_) {
        if (p.name == name) {
            p.defaultValue = p.value();
        }
    }
}

void Params::setRange(const std::string& name, double min, double max) {
    const auto it = std::find_if(params_.begin(), params_.end(),
                                 [&](const Param& p) { return p.name == name; });
    if (it == params_.end() || (it->type != ParamType::Float && it->type != ParamType::Int)) {
        throw ParamError("cannot set the range of '" + name + "': no such number parameter");
    }
    it->min = min;
    it->max = max;
    if (it->type == ParamType::Float) {
        float& v = *std::get<float*>(it->target);
        v = std::clamp(v, static_cast<float>(min), static_cast<float>(max));
    } else {
        int& v = *std::get<int*>(it->target);
        v = std::clamp(v, static_cast<int>(min), static_cast<int>(max));
    }
    touch();
}

void Params::restore(const std::string& name, const ParamValue& value) {
    const Param* p = find(name);
    // The member's type is the value's when the alternatives line up: float*, int*, ...; a
    // choice's value is its index (an int).
    const auto* choice = p == nullptr ? nullptr : std::get_if<ChoiceTarget>(&p->target);
    if (p == nullptr || (choice == nullptr && p->target.index() != value.index()) ||
        (choice != nullptr && !std::holds_alternative<int>(value))) {
        throw ParamError("cannot restore '" + name + "': no such parameter of that type");
    }
    if (choice != nullptr) {
        choice->select(std::get<int>(value));
    } else {
        std::visit(
            [&](const auto& member) {
                if constexpr (std::is_pointer_v<std::decay_t<decltype(member)>>) {
                    *member =
                        std::get<std::remove_pointer_t<std::decay_t<decltype(member)>>>(value);
                }
            },
            p->target);
    }
    if (p->onChange) {
        p->onChange();  // as set() does: what depends on the value follows it back
    }
    touch();
}

std::string Params::listing() const {
    std::size_t nameWidth = 4;
    std::size_t valueWidth = 5;
    std::size_t rangeWidth = 5;
    for (const Param& p : params_) {
        nameWidth = std::max(nameWidth, p.name.size());
        valueWidth = std::max(valueWidth, p.valueText().size());
        rangeWidth = std::max(rangeWidth, p.rangeText().size());
    }
    // "glsl": whether the name is also a uniform of the chapter's shaders, or used on the CPU.
    const int glslWidth = 9;  // "uniform" and two spaces
    std::ostringstream out;
    out << std::left << std::setw(static_cast<int>(nameWidth + 2)) << "name"
        << std::setw(static_cast<int>(valueWidth + 2)) << "value"
        << std::setw(static_cast<int>(rangeWidth + 2)) << "range" << std::setw(glslWidth) << "glsl"
        << "meaning\n";
    for (const Param& p : params_) {
        out << std::setw(static_cast<int>(nameWidth + 2)) << p.name
            << std::setw(static_cast<int>(valueWidth + 2)) << p.valueText()
            << std::setw(static_cast<int>(rangeWidth + 2)) << p.rangeText() << std::setw(glslWidth)
            << (p.uniform ? "uniform" : "CPU") << p.meaning << "\n";
    }
    return out.str();
}

}  // namespace water
