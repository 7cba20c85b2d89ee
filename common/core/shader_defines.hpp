// The defines that make one variant of a shader: named values, each set once, in order, that
// ShaderLibrary::load writes as "#define NAME VALUE" lines after the #version line. A chapter
// compiles a setting in (a model, a method, the camera's side) instead of branching on it in
// every pixel: the branches on these constants fold away, and a pixel pays for the code it runs.
//
//   ShaderDefines defines;
//   defines.set("NORMALS_METHOD", method).set("CAMERA_BELOW", below);
#pragma once

#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace water {

class ShaderDefines {
  public:
    // NAME = value; a name set again keeps its place and takes the new value.
    ShaderDefines& set(const std::string& name, int value) {
        for (auto& [existing, old] : values_) {
            if (existing == name) {
                old = value;
                return *this;
            }
        }
        values_.emplace_back(name, value);
        return *this;
    }
    ShaderDefines& set(const std::string& name, bool value) { return set(name, value ? 1 : 0); }
    // An enum's value as its number (the choice's index, for a choice parameter's enum).
    template <typename Enum, typename = std::enable_if_t<std::is_enum_v<Enum>>>
    ShaderDefines& set(const std::string& name, Enum value) {
        return set(name, static_cast<int>(value));
    }
    // All of `more`, in its order, after these.
    ShaderDefines& add(const ShaderDefines& more) {
        for (const auto& [name, value] : more.values_) {
            set(name, value);
        }
        return *this;
    }

    // "#define NAME VALUE\n" for each, in order.
    std::string text() const {
        std::string text;
        for (const auto& [name, value] : values_) {
            text += "#define " + name + " " + std::to_string(value) + "\n";
        }
        return text;
    }

  private:
    std::vector<std::pair<std::string, int>> values_;
};

}  // namespace water
