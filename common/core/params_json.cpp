#include "common/core/params_json.hpp"

#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <variant>

namespace water {
namespace {

// A float as the shortest decimal that reads back as the same float (0.1, not 0.100000001),
// and never "nan" or "inf" (a range's ends are finite; a value that is not would be a bug
// upstream, written as null). Ranges are floats held in doubles, so they go the same way.
std::string jsonNumber(double value) {
    if (value != value || value > 3.5e38 || value < -3.5e38) {
        return "null";
    }
    const auto asFloat = static_cast<float>(value);
    char buffer[32];
    for (int digits = 6; digits <= 9; ++digits) {
        std::snprintf(buffer, sizeof buffer, "%.*g", digits, static_cast<double>(asFloat));
        if (std::strtof(buffer, nullptr) == asFloat) {
            break;
        }
    }
    return buffer;
}

const char* typeName(ParamType type) {
    switch (type) {
        case ParamType::Float:
            return "float";
        case ParamType::Int:
            return "int";
        case ParamType::Bool:
            return "bool";
        case ParamType::Color:
            return "color";
        case ParamType::Choice:
            return "choice";
    }
    return "float";
}

std::string jsonValue(const Param& param, const ParamValue& value) {
    if (param.type == ParamType::Choice) {
        const int index = std::get<int>(value);
        const bool known = index >= 0 && static_cast<std::size_t>(index) < param.choices.size();
        return known ? jsonString(param.choices[static_cast<std::size_t>(index)]) : "null";
    }
    if (const auto* f = std::get_if<float>(&value)) {
        return jsonNumber(static_cast<double>(*f));
    }
    if (const auto* i = std::get_if<int>(&value)) {
        return std::to_string(*i);
    }
    if (const auto* b = std::get_if<bool>(&value)) {
        return *b ? "true" : "false";
    }
    const glm::vec3 c = std::get<glm::vec3>(value);
    return "[" + jsonNumber(static_cast<double>(c.r)) + ", " +
           jsonNumber(static_cast<double>(c.g)) + ", " + jsonNumber(static_cast<double>(c.b)) + "]";
}

// "light.intensity" is in the group "light"; a name without a dot is its own group.
std::string groupOf(const std::string& name) {
    const std::size_t dot = name.find('.');
    return dot == std::string::npos ? name : name.substr(0, dot);
}

}  // namespace

std::string jsonString(const std::string& text) {
    std::string out = "\"";
    for (const char c : text) {
        switch (c) {
            case '"':
                out += "\\\"";
                break;
            case '\\':
                out += "\\\\";
                break;
            case '\n':
                out += "\\n";
                break;
            case '\t':
                out += "\\t";
                break;
            default:
                if (static_cast<unsigned char>(c) < 0x20) {
                    char buffer[8];
                    std::snprintf(buffer, sizeof buffer, "\\u%04x", static_cast<unsigned>(c));
                    out += buffer;
                } else {
                    out += c;
                }
        }
    }
    return out + "\"";
}

std::string paramsJson(const Params& params) {
    std::ostringstream out;
    out << "[";
    bool first = true;
    for (const Param& p : params.all()) {
        out << (first ? "\n" : ",\n");
        first = false;
        out << "  {\"name\": " << jsonString(p.name)
            << ", \"group\": " << jsonString(groupOf(p.name)) << ", \"type\": \""
            << typeName(p.type) << "\", \"value\": " << jsonValue(p, p.value())
            << ", \"default\": " << jsonValue(p, p.defaultValue);
        if (p.type == ParamType::Float || p.type == ParamType::Int) {
            out << ", \"min\": " << jsonNumber(p.min) << ", \"max\": " << jsonNumber(p.max);
        }
        if (p.powerOfTwo) {
            out << ", \"powerOfTwo\": true";
        }
        if (p.type == ParamType::Choice) {
            out << ", \"choices\": [";
            for (std::size_t i = 0; i < p.choices.size(); ++i) {
                out << (i > 0 ? ", " : "") << jsonString(p.choices[i]);
            }
            out << "]";
        }
        out << ", \"uniform\": " << (p.uniform ? "true" : "false")
            << ", \"meaning\": " << jsonString(p.meaning) << "}";
    }
    out << (first ? "]" : "\n]");
    return out.str();
}

}  // namespace water
