#include "common/core/shader_source.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string_view>

// Both jobs here read text that anyone can write (a student's shader, a driver's log), so they
// scan each line once, left to right, with no regular expression: a backtracking regex
// (std::regex) recurses once per character and overflows the stack on a long line.

namespace water {
namespace {

constexpr int kMaxIncludeDepth = 16;

bool isSpace(char c) {
    return c == ' ' || c == '\t' || c == '\n' || c == '\v' || c == '\f' || c == '\r';
}

bool isDigit(char c) {
    return c >= '0' && c <= '9';
}

// Reads one line from left to right: each step consumes what it matches, or nothing.
class LineScanner {
  public:
    explicit LineScanner(std::string_view line) : rest_(line) {}

    // Skips white space; returns how many characters it skipped.
    std::size_t skipSpaces() {
        std::size_t n = 0;
        while (n < rest_.size() && isSpace(rest_[n])) {
            ++n;
        }
        rest_.remove_prefix(n);
        return n;
    }

    bool take(std::string_view literal) {
        if (rest_.substr(0, literal.size()) != literal) {
            return false;
        }
        rest_.remove_prefix(literal.size());
        return true;
    }

    // One or more digits, or an empty view when the line does not go on with a digit.
    std::string_view takeDigits() {
        std::size_t n = 0;
        while (n < rest_.size() && isDigit(rest_[n])) {
            ++n;
        }
        return takeFirst(n);
    }

    // Everything up to (not including) the first `stop`, or the rest of the line.
    std::string_view takeUntil(char stop) {
        return takeFirst(std::min(rest_.find(stop), rest_.size()));
    }

    std::string_view rest() const { return rest_; }
    bool atEnd() const { return rest_.empty(); }

  private:
    std::string_view takeFirst(std::size_t n) {
        const std::string_view first = rest_.substr(0, n);
        rest_.remove_prefix(n);
        return first;
    }

    std::string_view rest_;
};

// Calls `visit(line, number)` for each line of `text`, numbered from 1, without its "\n" or
// "\r\n". A last line without "\n" counts; an empty text has no lines.
template <class Visit>
void forEachLine(std::string_view text, Visit&& visit) {
    int number = 0;
    while (!text.empty()) {
        const std::size_t end = std::min(text.find('\n'), text.size());
        std::string_view line = text.substr(0, end);
        if (!line.empty() && line.back() == '\r') {
            line.remove_suffix(1);
        }
        visit(line, ++number);
        text.remove_prefix(std::min(end + 1, text.size()));
    }
}

// The name in `#include "name"` (white space allowed around each part), or nothing when the
// line is something else.
std::optional<std::string_view> includeName(std::string_view line) {
    LineScanner s(line);
    s.skipSpaces();
    if (!s.take("#")) {
        return std::nullopt;
    }
    s.skipSpaces();
    if (!s.take("include") || s.skipSpaces() == 0 || !s.take("\"")) {
        return std::nullopt;
    }
    const std::string_view name = s.takeUntil('"');
    if (name.empty() || !s.take("\"")) {
        return std::nullopt;
    }
    s.skipSpaces();
    return s.atEnd() ? std::optional<std::string_view>(name) : std::nullopt;
}

bool isVersionLine(std::string_view line) {
    LineScanner s(line);
    s.skipSpaces();
    if (!s.take("#")) {
        return false;
    }
    s.skipSpaces();
    return s.take("version") && (s.atEnd() || s.skipSpaces() > 0);
}

std::string tooLarge(const std::string& path) {
    return path + ": shader file is larger than the loader's limit of " +
           std::to_string(kMaxShaderFileBytes / (1024 * 1024)) + " MiB";
}

std::string readFile(const std::string& path) {
    namespace fs = std::filesystem;
    std::error_code error;
    const fs::file_status status = fs::status(path, error);
    if (fs::is_directory(status)) {
        throw ShaderError(path + ": cannot read shader file: it is a folder, not a file");
    }
    if (fs::exists(status) && !fs::is_regular_file(status)) {
        // A FIFO or a device would block the read or never end.
        throw ShaderError(path + ": cannot read shader file: it is not a regular file");
    }
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        throw ShaderError(path + ": cannot read shader file (missing or unreadable)");
    }
    std::string text;
    char buffer[1 << 16];
    while (in.read(buffer, sizeof buffer) || in.gcount() > 0) {
        text.append(buffer, static_cast<std::size_t>(in.gcount()));
        if (text.size() > kMaxShaderFileBytes) {
            throw ShaderError(tooLarge(path));
        }
    }
    if (in.bad()) {
        throw ShaderError(path + ": cannot read shader file (read error)");
    }
    return text;
}

// A NUL byte would end the source early for the driver (it reads C strings): say where it is.
void requireNoNul(const std::string& path, std::string_view text) {
    const std::size_t nul = text.find('\0');
    if (nul != std::string_view::npos) {
        const auto line = std::count(text.begin(), text.begin() + static_cast<long>(nul), '\n');
        throw ShaderError(path + ":" + std::to_string(line + 1) +
                          ": a NUL byte in the shader source (a binary file?)");
    }
}

// Where `#include "name"` in the file `including` points: next to that file if it exists there
// (a chapter's shader includes its neighbour without naming its own folder), else under the
// shader root ("common/lighting.glsl").
std::string resolveInclude(const std::string& including, std::string_view name,
                           const std::string& root) {
    namespace fs = std::filesystem;
    const fs::path folder = fs::path(including).parent_path();
    std::error_code error;
    if (!folder.empty() && fs::is_regular_file(folder / name, error)) {
        return (folder / name).lexically_normal().string();
    }
    return (fs::path(root) / name).lexically_normal().string();
}

void expand(const std::string& path, std::string_view text, const std::string& root,
            ShaderSource& out, int depth) {
    if (depth > kMaxIncludeDepth) {
        throw ShaderError(path + ": #include nested too deeply (a cycle?)");
    }
    if (text.size() > kMaxShaderFileBytes) {
        throw ShaderError(tooLarge(path));
    }
    requireNoNul(path, text);
    const std::string fileIndex = std::to_string(out.files.size());
    out.files.push_back(path);
    forEachLine(text, [&](std::string_view line, int number) {
        const std::optional<std::string_view> name = includeName(line);
        if (name) {
            const std::string included = resolveInclude(path, *name, root);
            if (std::find(out.files.begin(), out.files.end(), included) == out.files.end()) {
                std::string includedText;
                try {
                    includedText = readFile(included);
                } catch (const ShaderError& error) {
                    throw ShaderError(std::string(error.what()) + " (included from " + path + ":" +
                                      std::to_string(number) + ")");
                }
                out.text += "#line 1 " + std::to_string(out.files.size()) + "\n";
                expand(included, includedText, root, out, depth + 1);
            }
            out.text += "#line " + std::to_string(number + 1) + " " + fileIndex + "\n";
        } else if (depth > 0 && isVersionLine(line)) {
            out.text += "\n";  // an included complete shader: only the top file has #version
        } else {
            out.text.append(line);
            out.text += '\n';
        }
    });
}

// A location in a log line: the source-string number, the line and the message after it.
struct LogLocation {
    std::string_view source;
    std::string_view line;
    std::string kind;  // "error" or "warning" when the format puts it before the location
    std::string_view message;
};

// Mesa: "0:12(5): message".
std::optional<LogLocation> mesaLocation(std::string_view text) {
    LineScanner s(text);
    LogLocation at;
    at.source = s.takeDigits();
    if (at.source.empty() || !s.take(":")) {
        return std::nullopt;
    }
    at.line = s.takeDigits();
    if (at.line.empty() || !s.take("(") || s.takeDigits().empty() || !s.take("):")) {
        return std::nullopt;
    }
    s.skipSpaces();
    at.message = s.rest();
    return at;
}

// NVIDIA: "0(12) : message".
std::optional<LogLocation> nvidiaLocation(std::string_view text) {
    LineScanner s(text);
    LogLocation at;
    at.source = s.takeDigits();
    if (at.source.empty() || !s.take("(")) {
        return std::nullopt;
    }
    at.line = s.takeDigits();
    if (at.line.empty() || !s.take(")")) {
        return std::nullopt;
    }
    s.skipSpaces();
    if (!s.take(":")) {
        return std::nullopt;
    }
    s.skipSpaces();
    at.message = s.rest();
    return at;
}

// AMD and Apple: "ERROR: 0:12: message" (or WARNING).
std::optional<LogLocation> amdLocation(std::string_view text) {
    LineScanner s(text);
    LogLocation at;
    if (s.take("ERROR:")) {
        at.kind = "error";
    } else if (s.take("WARNING:")) {
        at.kind = "warning";
    } else {
        return std::nullopt;
    }
    s.skipSpaces();
    at.source = s.takeDigits();
    if (at.source.empty() || !s.take(":")) {
        return std::nullopt;
    }
    at.line = s.takeDigits();
    if (at.line.empty() || !s.take(":")) {
        return std::nullopt;
    }
    s.skipSpaces();
    at.message = s.rest();
    return at;
}

std::string fileName(std::string_view source, const std::vector<std::string>& files) {
    // Up to nine digits fit any index; a longer number names no file (and cannot overflow).
    if (source.size() <= 9) {
        std::size_t index = 0;
        for (char c : source) {
            index = index * 10 + static_cast<std::size_t>(c - '0');
        }
        if (index < files.size()) {
            return files[index];
        }
    }
    return "<source " + std::string(source) + ">";
}

// A log line cut to kMaxLogLineChars (not inside a UTF-8 character), saying how much is gone.
void appendLogLine(std::string& out, std::string_view line) {
    if (line.size() > kMaxLogLineChars) {
        std::size_t cut = kMaxLogLineChars;
        while (cut > 0 && (static_cast<unsigned char>(line[cut]) & 0xC0) == 0x80) {
            --cut;
        }
        out.append(line.substr(0, cut));
        out += " ... (" + std::to_string(line.size() - cut) + " more characters)\n";
        return;
    }
    out.append(line);
    out += '\n';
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

namespace {

std::string sourceName(const ShaderSource& source) {
    return source.files.empty() ? "<source>" : source.files.front();
}

// `text` with its #version line replaced by ES's and `declarations` after it; the lines after
// keep their numbers.
std::string asGlslEs(const std::string& text, const std::string& name,
                     const std::string& declarations) {
    const std::size_t end = text.find('\n');
    if (text.rfind("#version 330", 0) != 0 || end == std::string::npos) {
        throw ShaderError(name +
                          ":1: the browser build needs `#version 330 core` as the first line");
    }
    // ES has no default precision for floats in fragment shaders, nor for most sampler types.
    static const char* const kPrecision =
        "#version 300 es\n"
        "precision highp float;\n"
        "precision highp int;\n"
        "precision highp sampler2D;\n"
        "precision highp sampler3D;\n"
        "precision highp samplerCube;\n"
        "precision highp sampler2DShadow;\n"
        "precision highp sampler2DArray;\n"
        "precision highp isampler2D;\n"
        "precision highp usampler2D;\n";
    return kPrecision + declarations + "#line 2 0" + text.substr(end);
}

// Every `from` in `text` replaced by `to`; whether there was one.
bool replaceAll(std::string& text, const std::string& from, const std::string& to) {
    bool found = false;
    for (std::size_t at = text.find(from); at != std::string::npos;
         at = text.find(from, at + to.size())) {
        text.replace(at, from.size(), to);
        found = true;
    }
    return found;
}

// Where the body of `void main()` (or `void main(void)`) opens in `text`: just past its brace.
std::optional<std::size_t> mainBody(const std::string& text) {
    const auto skipSpaces = [&](std::size_t at) {
        while (at < text.size() && std::isspace(static_cast<unsigned char>(text[at])) != 0) {
            ++at;
        }
        return at;
    };
    const auto take = [&](std::size_t& at, const std::string& word) {
        if (text.compare(at, word.size(), word) != 0) {
            return false;
        }
        at += word.size();
        return true;
    };
    for (std::size_t start = text.find("void"); start != std::string::npos;
         start = text.find("void", start + 1)) {
        std::size_t at = start + 4;
        const std::size_t name = skipSpaces(at);
        if (name == at || !take(at = name, "main")) {
            continue;
        }
        at = skipSpaces(at);
        if (!take(at, "(")) {
            continue;
        }
        at = skipSpaces(at);
        take(at, "void");
        at = skipSpaces(at);
        if (take(at, ")") && take(at = skipSpaces(at), "{")) {
            return at;
        }
    }
    return std::nullopt;
}

// Puts `statement` right after the opening brace of main(), on the same line.
void prependToMain(std::string& text, const std::string& name, const std::string& statement) {
    const std::optional<std::size_t> body = mainBody(text);
    if (!body) {
        throw ShaderError(name + ": no main() to clip in, for the browser build");
    }
    text.insert(*body, " " + statement);
}

}  // namespace

GlslEsProgram glslEs300(const ShaderSource& vertex, const ShaderSource& fragment) {
    std::string vertexText = vertex.text;
    std::string fragmentText = fragment.text;
    const std::string varying = kClipDistanceVarying;
    const std::string onSwitch = kClipDistanceSwitch;
    std::string vertexDeclarations;
    std::string fragmentDeclarations;
    if (replaceAll(vertexText, "gl_ClipDistance[0]", varying)) {
        vertexDeclarations = "out float " + varying + ";\n";
        fragmentDeclarations = "in float " + varying + ";\nuniform bool " + onSwitch + ";\n";
        prependToMain(fragmentText, sourceName(fragment),
                      "if (" + onSwitch + " && " + varying + " < 0.0) discard;");
    }
    return {asGlslEs(vertexText, sourceName(vertex), vertexDeclarations),
            asGlslEs(fragmentText, sourceName(fragment), fragmentDeclarations)};
}

std::string mapShaderLog(const std::string& log, const std::vector<std::string>& files) {
    std::string out;
    forEachLine(log, [&](std::string_view line, int) {
        std::optional<LogLocation> at = mesaLocation(line);
        if (!at) {
            at = nvidiaLocation(line);
        }
        if (!at) {
            at = amdLocation(line);
        }
        if (at) {
            const std::string kind = at->kind.empty() ? "" : at->kind + ": ";
            appendLogLine(out, fileName(at->source, files) + ":" + std::string(at->line) + ": " +
                                   kind + std::string(at->message));
        } else if (!line.empty()) {
            appendLogLine(out, line);
        }
    });
    return out;
}

}  // namespace water
