// Chapter parameters: declared once, with a default, a range and a one-line meaning.
// `--set`, `--list-params`, the ImGui panel and the shader uniforms all come from that one
// declaration. Pure C++ (no GL): the uniforms are set in common/gl/shader.cpp.
#pragma once

#include <glm/vec3.hpp>

#include <functional>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <variant>
#include <vector>

namespace water {

// An unknown name or a value that does not parse or is out of range.
class ParamError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

enum class ParamType { Float, Int, Bool, Color, Choice };

// A parameter's value as the member holds it (Choice: the index, an int).
using ParamValue = std::variant<float, int, bool, glm::vec3>;

// The member a choice parameter is bound to: an enum (or an int), read and written as the index
// of its choice in the list, so that code compares the enum's names, never the list's order.
struct ChoiceTarget {
    void* member = nullptr;
    int (*read)(const void* member) = nullptr;
    void (*write)(void* member, int index) = nullptr;

    int index() const { return read(member); }
    void select(int index) const { write(member, index); }
};

struct Param {
    std::string name;     // "light.intensity": also the GLSL uniform name
    std::string meaning;  // one line, shown in --list-params and as the UI tooltip
    ParamType type = ParamType::Float;
    std::variant<float*, int*, bool*, glm::vec3*, ChoiceTarget> target;  // the chapter's member
    ParamValue defaultValue;
    double min = 0.0;  // Float and Int
    double max = 0.0;
    bool powerOfTwo = false;           // Int: only powers of two are valid
    std::vector<std::string> choices;  // Choice: the names; the value is the index
    bool uniform = true;               // false: CPU-side only, never sent to shaders
    // Called right after the value changes (from --set or the panel), before anything else is
    // set: a preset switch writes the parameters it stands for here, so that a later --set of
    // one of them still wins.
    std::function<void()> onChange;

    std::string valueText() const;  // the current value as --set would take it
    ParamValue value() const;       // the current value, exactly (a choice: its index)
    std::string rangeText() const;  // "0..1", "on|off", "gold|silver|..."
};

class Params {
  public:
    // Each add* binds a chapter member, sets it to the default and returns the entry, so a
    // chapter can adjust it (e.g. `.uniform = false`).
    Param& addFloat(std::string name, float* value, float defaultValue, float min, float max,
                    std::string meaning);
    Param& addInt(std::string name, int* value, int defaultValue, int min, int max,
                  std::string meaning);
    Param& addPowerOfTwo(std::string name, int* value, int defaultValue, int min, int max,
                         std::string meaning);
    Param& addBool(std::string name, bool* value, bool defaultValue, std::string meaning);
    Param& addColor(std::string name, glm::vec3* value, glm::vec3 defaultValue,
                    std::string meaning);
    // A choice bound to an enum whose values are 0, 1, ... in the order of `choices` (or to an
    // int, the index itself).
    template <typename Choice>
    Param& addChoice(std::string name, Choice* value, std::vector<std::string> choices,
                     Choice defaultValue, std::string meaning) {
        static_assert(std::is_enum_v<Choice> || std::is_same_v<Choice, int>,
                      "a choice is bound to an enum or an int");
        const ChoiceTarget target{value,
                                  [](const void* member) {
                                      return static_cast<int>(*static_cast<const Choice*>(member));
                                  },
                                  [](void* member, int index) {
                                      *static_cast<Choice*>(member) = static_cast<Choice>(index);
                                  }};
        return addChoiceTarget(std::move(name), target, std::move(choices),
                               static_cast<int>(defaultValue), std::move(meaning));
    }

    // Parses and sets one value from text, as `--set NAME=VALUE` gives it. Throws ParamError.
    void set(const std::string& name, const std::string& text);
    // Gives a parameter declared elsewhere (a shared part's) a new default, as text like set():
    // the value and the default shown by --list-params. Throws ParamError like set().
    void setDefault(const std::string& name, const std::string& text);
    // Narrows or widens a number parameter's range (one that depends on another parameter:
    // chapter 03's zoom is at most the volume's size). A value outside it is taken to its end.
    // Throws ParamError for an unknown name or a parameter that is not a number.
    void setRange(const std::string& name, double min, double max);
    // Puts back a value taken with Param::value(), bit for bit (text would not: "%.7g" does
    // not give every float back), and runs the parameter's onChange as set() does. Throws
    // ParamError for an unknown name or another type.
    void restore(const std::string& name, const ParamValue& value);
    // Marks a change made from outside set() (the UI panel writes the members directly).
    void touch() { ++revision_; }

    const Param* find(const std::string& name) const;
    const std::vector<Param>& all() const { return params_; }
    std::vector<Param>& all() { return params_; }

    // Goes up on every change: a chapter rebuilds what depends on parameters when it moves.
    unsigned revision() const { return revision_; }

    // The --list-params table, one parameter a line: name, value, range, "uniform" or "CPU"
    // (column glsl), meaning. Columns start where their headings do (scripts/param_tables.py
    // reads it that way).
    std::string listing() const;

  private:
    Param& add(Param param);
    Param& addChoiceTarget(std::string name, ChoiceTarget target, std::vector<std::string> choices,
                           int defaultIndex, std::string meaning);
    std::vector<Param> params_;
    unsigned revision_ = 0;
};

}  // namespace water
