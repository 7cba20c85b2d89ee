#include "common/core/shader_source.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

namespace water {
namespace {

std::string readFile(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        throw ShaderError(path + ": cannot read shader file (missing or unreadable)");
    }
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

// Where `#include "name"` in the file `including` points: next to that file if it exists there
// (a chapter's shader includes its neighbour without naming its own folder), else under the
// shader root ("common/lighting.glsl").
std::string resolveInclude(const std::string& including, const std::string& name,
                           const std::string& root) {
    namespace fs = std::filesystem;
    const fs::path folder = fs::path(including).parent_path();
    std::error_code error;
    if (!folder.empty() && fs::is_regular_file(folder / name, error)) {
        return (folder / name).lexically_normal().string();
    }
    return (fs::path(root) / name).lexically_normal().string();
}

void expand(const std::string& path, const std::string& text, const std::string& root,
            ShaderSource& out, int depth) {
    if (depth > 16) {
        throw ShaderError(path + ": #include nested too deeply (a cycle?)");
    }
    const int fileIndex = static_cast<int>(out.files.size());
    out.files.push_back(path);
    std::istringstream lines(text);
    static const std::regex includeLine(R"(^\s*#\s*include\s+"([^"]+)\"\s*$)");
    std::string line;
    int lineNumber = 0;
    while (std::getline(lines, line)) {
        ++lineNumber;
        if (!line.empty() && line.back() == '\r') {
            line.pop_back();
        }
        std::smatch match;
        if (depth > 0 && line.rfind("#version", 0) == 0) {
            // An included file's own #version line: one chapter's shader may include another's
            // whole, and only the top file's #version may stand (as its first line).
            out.text += "\n";
        } else if (std::regex_match(line, match, includeLine)) {
            const std::string included = resolveInclude(path, match[1].str(), root);
            if (std::find(out.files.begin(), out.files.end(), included) == out.files.end()) {
                const int includedIndex = static_cast<int>(out.files.size());
                out.text += "#line 1 " + std::to_string(includedIndex) + "\n";
                expand(included, readFile(included), root, out, depth + 1);
            }
            out.text +=
                "#line " + std::to_string(lineNumber + 1) + " " + std::to_string(fileIndex) + "\n";
        } else {
            out.text += line + "\n";
        }
    }
}

}  // namespace

ShaderSource loadShaderSource(const std::string& path, const std::string& includeRoot) {
    ShaderSource source;
    expand(path, readFile(path), includeRoot, source, 0);
    return source;
}

ShaderSource shaderSourceFromText(const std::string& name, const std::string& text,
                                  const std::string& includeRoot) {
    ShaderSource source;
    expand(name, text, includeRoot, source, 0);
    return source;
}

void addDefines(ShaderSource& source, const std::string& defines) {
    if (defines.empty()) {
        return;
    }
    std::string block = defines;
    if (block.back() != '\n') {
        block += '\n';
    }
    const std::size_t end = source.text.find('\n');
    const bool versioned = source.text.rfind("#version", 0) == 0 && end != std::string::npos;
    if (versioned) {
        source.text.insert(end + 1, block + "#line 2 0\n");
    } else {
        source.text.insert(0, block + "#line 1 0\n");
    }
}

std::string mapShaderLog(const std::string& log, const std::vector<std::string>& files) {
    static const std::regex mesa(R"(^(\d+):(\d+)\(\d+\):\s*(.*)$)");
    static const std::regex nvidia(R"(^(\d+)\((\d+)\)\s*:\s*(.*)$)");
    static const std::regex amd(R"(^(ERROR|WARNING):\s*(\d+):(\d+):\s*(.*)$)");
    auto fileName = [&](const std::string& index) {
        const std::size_t i = std::stoul(index);
        return i < files.size() ? files[i] : "<source " + index + ">";
    };
    std::istringstream lines(log);
    std::string line;
    std::string out;
    while (std::getline(lines, line)) {
        std::smatch m;
        if (std::regex_match(line, m, mesa) || std::regex_match(line, m, nvidia)) {
            out += fileName(m[1].str()) + ":" + m[2].str() + ": " + m[3].str() + "\n";
        } else if (std::regex_match(line, m, amd)) {
            std::string kind = m[1].str();
            std::transform(kind.begin(), kind.end(), kind.begin(),
                           [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
            out += fileName(m[2].str()) + ":" + m[3].str() + ": " + kind + ": " + m[4].str() + "\n";
        } else if (!line.empty()) {
            out += line + "\n";
        }
    }
    return out;
}

}  // namespace water
