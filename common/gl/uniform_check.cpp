#include "common/gl/uniform_check.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

namespace water {
namespace {

bool isWordChar(char c) {
    return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_';
}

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

// GLSL as its tokens: identifiers one space apart, other characters as they are, no other
// whitespace, and every array index as "[]". "lights [i + 1] . color" is "lights[].color".
std::string tokenText(const std::string& code) {
    std::string out;
    for (std::size_t i = 0; i < code.size();) {
        const char c = code[i];
        if (isWordChar(c)) {
            if (!out.empty() && isWordChar(out.back())) {
                out += ' ';
            }
            for (; i < code.size() && isWordChar(code[i]); ++i) {
                out += code[i];
            }
        } else if (c == '[') {
            int depth = 0;
            for (; i < code.size(); ++i) {
                depth += code[i] == '[' ? 1 : code[i] == ']' ? -1 : 0;
                if (depth == 0) {
                    break;
                }
            }
            out += "[]";
            ++i;
        } else {
            if (std::isspace(static_cast<unsigned char>(c)) == 0) {
                out += c;
            }
            ++i;
        }
    }
    return out;
}

// Whether code in tokenText's form reads `name` ("water.ior", "lights[0].color") as a whole.
bool reads(const std::string& tokens, const std::string& name) {
    const std::string wanted = tokenText(name);
    for (std::size_t at = tokens.find(wanted); at != std::string::npos;
         at = tokens.find(wanted, at + 1)) {
        const std::size_t end = at + wanted.size();
        const bool startsWord = at == 0 || (!isWordChar(tokens[at - 1]) && tokens[at - 1] != '.');
        const bool endsWord = end == tokens.size() || !isWordChar(tokens[end]);
        if (startsWord && endsWord) {
            return true;
        }
    }
    return false;
}

// "highp float a, b[3]" -> its type and its names: ("float", {"a", "b"}).
std::pair<std::string, std::vector<std::string>> declaration(const std::string& text) {
    static const std::vector<std::string> qualifiers{"highp",  "mediump",       "lowp", "flat",
                                                     "smooth", "noperspective", "const"};
    std::string type;
    std::vector<std::string> names;
    std::stringstream parts(text);
    std::string part;
    while (std::getline(parts, part, ',')) {
        std::stringstream words(tokenText(part.substr(0, part.find('['))));
        std::vector<std::string> kept;
        std::string word;
        while (words >> word) {
            if (std::find(qualifiers.begin(), qualifiers.end(), word) == qualifiers.end()) {
                kept.push_back(word);
            }
        }
        if (type.empty() && kept.size() >= 2) {
            type = kept[kept.size() - 2];
        }
        if (!kept.empty()) {
            names.push_back(kept.back());
        }
    }
    return {type, names};
}

// Each struct's members: (type, name) in order.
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

// The word that starts at `at` in tokenText's form, or empty.
std::string wordAt(const std::string& tokens, std::size_t at) {
    std::size_t end = at;
    while (end < tokens.size() && isWordChar(tokens[end])) {
        ++end;
    }
    return tokens.substr(at, end - at);
}

// Each place where the keyword starts a declaration, with the text up to `until` after it.
std::vector<std::string> declarationsAfter(const std::string& tokens, const std::string& keyword,
                                           char until) {
    std::vector<std::string> found;
    const std::string key = keyword + " ";
    for (std::size_t at = tokens.find(key); at != std::string::npos;
         at = tokens.find(key, at + 1)) {
        if (at > 0 && isWordChar(tokens[at - 1])) {
            continue;  // the end of a longer word
        }
        const std::size_t start = at + key.size();
        const std::size_t end = tokens.find(until, start);
        if (end == std::string::npos) {
            break;
        }
        found.push_back(tokens.substr(start, end - start));
    }
    return found;
}

// The uniforms `tokens` (code in tokenText's form) declares: each member of a uniform struct by
// its full name and, with `plain`, each uniform of another type by its own.
std::vector<std::string> declaredUniforms(const std::string& tokens, bool plain) {
    Structs structs;
    for (const std::string& text : declarationsAfter(tokens, "struct", '}')) {
        const std::string name = wordAt(text, 0);
        const std::size_t open = text.find('{');
        if (name.empty() || open == std::string::npos) {
            continue;
        }
        std::vector<std::pair<std::string, std::string>>& members = structs[name];
        std::stringstream body(text.substr(open + 1));
        std::string line;
        while (std::getline(body, line, ';')) {
            const auto [type, names] = declaration(line);
            for (const std::string& member : names) {
                members.emplace_back(type, member);
            }
        }
    }
    std::vector<std::string> out;
    for (const std::string& whole : declarationsAfter(tokens, "uniform", ';')) {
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

// "weights[0]" at the end is "weights" (an array by its first element); "lights[0].color" stays.
std::string withoutArrayEnd(const std::string& name) {
    const std::string suffix = "[0]";
    if (name.size() > suffix.size() &&
        name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0) {
        return name.substr(0, name.size() - suffix.size());
    }
    return name;
}

std::set<std::string> activeUniforms(const Program& program) {
    std::set<std::string> names;
    for (const std::string& name : program.activeUniforms()) {
        names.insert(withoutArrayEnd(name));
    }
    return names;
}

bool isParamsFile(const std::string& file) {
    return std::filesystem::path(file).filename() == "params.glsl";
}

// A shader file as the warnings name it: from the shader root, where it lies inside it.
std::string shown(const std::string& file, const std::string& root) {
    const std::filesystem::path relative = std::filesystem::path(file).lexically_relative(root);
    return relative.empty() || *relative.begin() == ".." ? file : relative.string();
}

// What a check needs of a shader file, read once per check (the programs share their files).
struct SourceFile {
    std::vector<std::string> declared;  // every uniform, struct members by their full names
    std::vector<std::string> members;   // the struct members only
    std::string tokens;                 // its code in tokenText's form
};

class Sources {
  public:
    const SourceFile& operator[](const std::string& path) {
        auto it = files_.find(path);
        if (it == files_.end()) {
            std::ifstream in(path, std::ios::binary);
            std::stringstream text;
            text << in.rdbuf();
            const std::string tokens = tokenText(withoutComments(text.str()));
            it = files_
                     .emplace(path, SourceFile{declaredUniforms(tokens, true),
                                               declaredUniforms(tokens, false), tokens})
                     .first;
        }
        return it->second;
    }

  private:
    std::map<std::string, SourceFile> files_;
};

// The members of a program's params.glsl structs that it uses but that nothing sets: active
// (the driver keeps them), read by its code outside the params.glsl files (a driver may keep
// every member of a struct it uses: Mesa does), and set neither by a parameter nor by code (a
// setter asked for the name in any of the chapter's programs, as for sun.direction). Each as
// (name, the params.glsl that declares it).
std::vector<std::pair<std::string, std::string>> unsetMembers(
    const Program& program, const Params& params, const std::vector<const Program*>& programs,
    Sources& sources) {
    const std::set<std::string> active = activeUniforms(program);
    auto readByCode = [&](const std::string& name) {
        return std::any_of(program.files().begin(), program.files().end(),
                           [&](const std::string& file) {
                               return !isParamsFile(file) && reads(sources[file].tokens, name);
                           });
    };
    auto setSomewhere = [&](const std::string& name) {
        const Param* p = params.find(name);
        return (p != nullptr && p->uniform) ||
               std::any_of(programs.begin(), programs.end(),
                           [&](const Program* other) { return other->setsUniform(name); });
    };
    std::vector<std::pair<std::string, std::string>> unset;
    for (const std::string& file : program.files()) {
        if (!isParamsFile(file)) {
            continue;
        }
        for (const std::string& member : sources[file].members) {
            if (active.count(member) > 0 && !setSomewhere(member) && readByCode(member)) {
                unset.emplace_back(member, file);
            }
        }
    }
    return unset;
}

}  // namespace

std::vector<std::string> uniformStructMembers(const std::string& glsl) {
    return declaredUniforms(tokenText(withoutComments(glsl)), false);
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
    Sources sources;
    // A parameter's uniform: active in a program, or declared in a source (a variant may compile
    // out the code that uses it, and with it the uniform).
    std::set<std::string> known;
    for (const Program* program : programs) {
        const std::set<std::string> active = activeUniforms(*program);
        known.insert(active.begin(), active.end());
        for (const std::string& file : program->files()) {
            known.insert(sources[file].declared.begin(), sources[file].declared.end());
        }
    }
    for (const Param& p : params.all()) {
        if (p.uniform && known.count(p.name) == 0) {
            warn(p.name, "parameter '" + p.name +
                             "' is a uniform in none of the chapter's programs (is its name "
                             "misspelt here or in the GLSL?)");
        }
    }
    for (const Program* program : programs) {
        if (!program->used()) {
            continue;  // its uniforms are set when it is first drawn with
        }
        for (const auto& [member, file] : unsetMembers(*program, params, programs, sources)) {
            warn(member, "uniform '" + member + "' of " + shown(file, shaders.root()) +
                             " is set by no parameter (is its name misspelt here or in the "
                             "parameter's declaration?)");
        }
    }
    return warnings;
}

}  // namespace water
