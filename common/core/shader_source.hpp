// GLSL source handling that needs no GL context: `#include "file"` and error-line mapping.
// GLSL 3.30 has no #include; this loader adds one so the shared GLSL helpers in
// shaders/common/ are written once, and it keeps every error pointing at the right file.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

namespace water {

// A shader that cannot be read, compiled or linked. The message has the form
// "path:line: message" wherever the driver gives a line.
class ShaderError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

// The largest shader file the loader reads (each file on its own, included ones too): past
// it, the file is refused with a message naming it rather than fed to the driver.
constexpr std::size_t kMaxShaderFileBytes = std::size_t{1} << 20;  // 1 MiB

// Each line of a mapped driver log is cut to this many characters (a long identifier in an
// error would otherwise fill the terminal and the panel).
constexpr std::size_t kMaxLogLineChars = 1000;

struct ShaderSource {
    std::string text;                // what the driver compiles
    std::vector<std::string> files;  // files[i] is GLSL source-string number i in #line
};

// Reads `path` and expands each `#include "name"` line, once per file, with the file `name`
// next to the including file if there is one, else includeRoot/name.
// Inserts `#line` directives so that line numbers in driver errors stay those of each file.
// A `#version` line in an included file becomes an empty line (the line numbers stay right),
// so one chapter's complete shader can be included whole by a later chapter's; the top file
// keeps its own #version as its first line.
// Throws ShaderError naming the full path of a file that is missing, unreadable, a folder or
// not a regular file, larger than kMaxShaderFileBytes, or holds a NUL byte (with its line);
// for an included file, the message also names the file and line that include it.
ShaderSource loadShaderSource(const std::string& path, const std::string& includeRoot);

// The same for GLSL held in memory (tests build their shaders this way); `name` stands for
// the text in error messages and is files[0].
ShaderSource shaderSourceFromText(const std::string& name, const std::string& text,
                                  const std::string& includeRoot);

// Puts `defines` ("#define NAME VALUE" lines) right after the source's #version line, with a
// #line directive after them so that the file's own line numbers stay right. A shader made in
// variants (one per setting that changes which code runs) is compiled with these: the branches
// on them fold away, and a pixel pays only for the code the setting needs. Nothing changes for
// empty defines.
void addDefines(ShaderSource& source, const std::string& defines);

// A program's two shaders as GLSL ES 3.00, for WebGL2 (the browser build compiles every program
// through this). In each, the first line, `#version 330 core`, becomes `#version 300 es` with
// a default precision of highp for floats, ints and every sampler type, and a #line directive
// keeps the file's line numbers. ES has no clip distances: a vertex shader's
// gl_ClipDistance[0] becomes the output `kClipDistanceVarying`, and the fragment shader
// discards, first thing in main(), a fragment where it is negative while the uniform
// `kClipDistanceSwitch` is on (common/gl/clip_distance.hpp). Other GLSL 3.30 that ES lacks is
// left as it is: the driver's error names it. Throws ShaderError, naming the file, for a
// shader whose first line is not `#version 330`, or a fragment shader without main().
struct GlslEsProgram {
    std::string vertex;
    std::string fragment;
};
inline constexpr const char* kClipDistanceVarying = "waterClipDistance0";
inline constexpr const char* kClipDistanceSwitch = "waterClipDistance0On";
GlslEsProgram glslEs300(const ShaderSource& vertex, const ShaderSource& fragment);

// Rewrites a driver's compile log so each "0:12(5): error ..." (Mesa), "0(12) : error ..."
// (NVIDIA) or "ERROR: 0:12: ..." (AMD, Apple) line reads "path:12: error ...". Other lines
// pass through, empty ones are dropped, and each is cut to kMaxLogLineChars.
std::string mapShaderLog(const std::string& log, const std::vector<std::string>& files);

}  // namespace water
