#include "common/gl/uniform_check.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>

namespace water {
namespace {

// The text without its comments (a comment becomes a space, so tokens stay apart).
std::string withoutComments(const std::string& glsl) {
    std::string out;
    for (std::size_t i = 0; i < glsl.size(); ++i) {
        if (glsl.compare(i, 2, "//") == 0) {
            i = glsl.find('\n', i);
            if (i == std::string::npos) {
                break;
            }
            out += '\n';
        } else if (glsl.compare(i, 2, "/*") == 0) {
            const std::size_t end = glsl.find("*/", i + 2);
            i = end == std::string::npos ? glsl.size() : end + 1;
            out += ' ';
        } else {
            out += glsl[i];
        }
    }
    return out;
}

// "float a, b[3]" -> its type and its names without array sizes: ("float", {"a", "b"}).
std::pair<std::string, std::vector<std::string>> declaration(const std::string& text) {
    static const std::regex word(R"([A-Za-z_]\w*)");
    static const std::set<std::string> qualifiers{"highp",  "mediump",       "lowp", "flat",
                                                  "smooth", "noperspective", "const"};
    std::string type;
    std::vector<std::string> names;
    std::stringstream parts(text);
    std::string part;
    while (std::getline(parts, part, ',')) {
        const std::string beforeArray = part.substr(0, part.find('['));
        std::vector<std::string> words;
        for (auto it = std::sregex_iterator(beforeArray.begin(), beforeArray.end(), word);
             it != std::sregex_iterator(); ++it) {
            if (qualifiers.count(it->str()) == 0) {
                words.push_back(it->str());
            }
        }
        if (type.empty() && words.size() >= 2) {
            type = words[words.size() - 2];
        }
        if (!words.empty()) {
            names.push_back(words.back());
        }
    }
    return {type, names};
}

using Structs = std::map<std::string, std::vector<std::pair<std::string, std::string>>>;

void addMembers(const Structs& structs, const std::string& type, const std::string& prefix,
                std::vector<std::string>& out, int depth) {
    const auto it = structs.find(type);
    if (it == structs.end() || depth > 8) {
        return;
    }
    for (const auto& [memberType, member] : it->second) {
        if (structs.count(memberType) > 0) {
            addMembers(structs, memberType, prefix + member + ".", out, depth + 1);
        } else {
            out.push_back(prefix + member);
        }
    }
}

std::string readFile(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
}

// "lights[0]" stays (a struct array's first element); "weights[0]" at the end is "weights".
std::string withoutArrayEnd(const std::string& name) {
    const std::string suffix = "[0]";
    if (name.size() > suffix.size() &&
        name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0) {
        return name.substr(0, name.size() - suffix.size());
    }
    return name;
}

// A shader file as the warnings name it: from the shader root, where it lies inside it.
std::string shown(const std::string& file, const std::string& root) {
    const std::filesystem::path relative = std::filesystem::path(file).lexically_relative(root);
    return relative.empty() || *relative.begin() == ".." ? file : relative.string();
}

// A GLSL name as a pattern that finds it in code: "water.ior" also as "water . ior", and
// "lights[0].color" as "lights[i].color".
std::regex usePattern(const std::string& name) {
    std::string pattern = "\\b";
    bool inIndex = false;
    for (const char c : name) {
        if (c == '.') {
            pattern += "\\s*\\.\\s*";
        } else if (c == '[') {
            pattern += "\\s*\\[[^\\]]*\\]";  // any index
            inIndex = true;
        } else if (c == ']') {
            inIndex = false;
        } else if (!inIndex) {
            pattern += c;
        }
    }
    return std::regex(pattern + "\\b");
}

bool isParamsFile(const std::string& file) {
    return std::filesystem::path(file).filename() == "params.glsl";
}

}  // namespace

namespace {

// The uniforms `glsl` declares: each member of a uniform struct by its full name and, with
// `plain`, each uniform of another type by its own.
std::vector<std::string> declaredUniforms(const std::string& glsl, bool plain) {
    const std::string text = withoutComments(glsl);
    Structs structs;
    static const std::regex structDecl(R"(\bstruct\s+([A-Za-z_]\w*)\s*\{([^}]*)\})");
    for (auto it = std::sregex_iterator(text.begin(), text.end(), structDecl);
         it != std::sregex_iterator(); ++it) {
        std::vector<std::pair<std::string, std::string>>& members = structs[(*it)[1].str()];
        std::stringstream body((*it)[2].str());
        std::string line;
        while (std::getline(body, line, ';')) {
            const auto [type, names] = declaration(line);
            for (const std::string& name : names) {
                members.emplace_back(type, name);
            }
        }
    }
    std::vector<std::string> out;
    static const std::regex uniformDecl(R"(\buniform\s+([^;]+);)");
    for (auto it = std::sregex_iterator(text.begin(), text.end(), uniformDecl);
         it != std::sregex_iterator(); ++it) {
        const std::string whole = (*it)[1].str();
        const auto [type, names] = declaration(whole);
        const bool array = whole.find('[') != std::string::npos;
        for (const std::string& name : names) {
            if (structs.count(type) > 0) {
                addMembers(structs, type, name + (array ? "[0]." : "."), out, 0);
            } else if (plain) {
                out.push_back(name);
            }
        }
    }
    return out;
}

}  // namespace

std::vector<std::string> uniformStructMembers(const std::string& glsl) {
    return declaredUniforms(glsl, false);
}

// The members of a program's params.glsl structs that it uses but that nothing sets: active
// (the driver keeps them), read by its code outside the params.glsl files (a driver may keep every
// member of a struct it uses: Mesa does), and set neither by a parameter nor by code (a setter
// asked for the name in any of the chapter's programs, as for sun.direction).
std::vector<UniformCheck::UnsetMember> UniformCheck::unsetMembers(
    const Program& program, const Params& params, const std::vector<const Program*>& programs) {
    std::set<std::string> active;
    for (const std::string& name : program.activeUniforms()) {
        active.insert(withoutArrayEnd(name));
    }
    std::string code;
    for (const std::string& file : program.files()) {
        if (!isParamsFile(file)) {
            code += withoutComments(readFile(file)) + "\n";
        }
    }
    auto setSomewhere = [&](const std::string& name) {
        const Param* p = params.find(name);
        if (p != nullptr && p->uniform) {
            return true;
        }
        return std::any_of(programs.begin(), programs.end(),
                           [&](const Program* other) { return other->setsUniform(name); });
    };
    std::vector<UnsetMember> unset;
    for (const std::string& file : program.files()) {
        if (!isParamsFile(file)) {
            continue;
        }
        for (const std::string& member : uniformStructMembers(readFile(file))) {
            if (active.count(member) > 0 && !setSomewhere(member) &&
                std::regex_search(code, usePattern(member))) {
                unset.push_back(UnsetMember{member, file});
            }
        }
    }
    return unset;
}

std::string UniformCheck::stateOf(const ShaderLibrary& shaders) {
    std::string state = std::to_string(shaders.revision()) + ":";
    for (const Program* program : shaders.programs()) {
        state += program->used() ? '1' : '0';
    }
    return state;
}

bool UniformCheck::due(const ShaderLibrary& shaders) const {
    return stateOf(shaders) != checked_;
}

std::vector<std::string> UniformCheck::check(const Params& params, const ShaderLibrary& shaders) {
    checked_ = stateOf(shaders);
    std::vector<std::string> warnings;
    auto warn = [&](const std::string& name, const std::string& text) {
        if (warned_.insert(name).second) {
            warnings.push_back(text);
        }
    };
    const std::vector<const Program*> programs = shaders.programs();
    std::set<std::string> active;
    for (const Program* program : programs) {
        for (const std::string& name : program->activeUniforms()) {
            active.insert(withoutArrayEnd(name));
        }
    }
    // Declared in a source is enough: a variant may compile the code that uses it out.
    std::set<std::string> declared;
    for (const Program* program : programs) {
        for (const std::string& file : program->files()) {
            for (const std::string& name : declaredUniforms(readFile(file), true)) {
                declared.insert(name);
            }
        }
    }
    for (const Param& p : params.all()) {
        if (p.uniform && active.count(p.name) == 0 && declared.count(p.name) == 0) {
            warn(p.name, "parameter '" + p.name +
                             "' is a uniform in none of the chapter's programs (is its name "
                             "misspelt here or in the GLSL?)");
        }
    }
    for (const Program* program : programs) {
        if (!program->used()) {
            continue;  // its uniforms are set when it is first drawn with
        }
        for (const UnsetMember& member : unsetMembers(*program, params, programs)) {
            warn(member.name, "uniform '" + member.name + "' of " +
                                  shown(member.file, shaders.root()) +
                                  " is set by no parameter (is its name misspelt here or in the "
                                  "parameter's declaration?)");
        }
    }
    return warnings;
}

}  // namespace water
