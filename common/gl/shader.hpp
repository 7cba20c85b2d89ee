// GLSL programs read from files, with uniforms set by name and from chapter parameters,
// and a library that hot-reloads them when their files change.
#pragma once

#include "common/core/params.hpp"
#include "common/core/shader_defines.hpp"
#include "common/core/shader_source.hpp"
#include "common/gl/gl_objects.hpp"

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <filesystem>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

namespace water {

class Program {
  public:
    // Compiles and links; throws ShaderError with "file:line: message" lines.
    static Program fromFiles(const std::string& vertexPath, const std::string& fragmentPath,
                             const std::string& includeRoot, const std::string& defines = "");
    static Program fromSources(const ShaderSource& vertex, const ShaderSource& fragment);

    void use() const;
    GLuint id() const { return program_.id(); }

    // Uniform setters on the current program (call use() first). A name the program does
    // not have (or the compiler removed) is ignored, as glUniform* does with location -1.
    void set(const std::string& name, float v) const;
    void set(const std::string& name, int v) const;
    void set(const std::string& name, bool v) const;
    void set(const std::string& name, glm::vec2 v) const;
    void set(const std::string& name, glm::vec3 v) const;
    void set(const std::string& name, glm::vec4 v) const;
    void set(const std::string& name, const glm::mat4& v) const;
    // Binds `texture` to texture unit `unit` and points the sampler `sampler` at it.
    void setTexture(const std::string& sampler, const Texture& texture, int unit) const;
    // Every parameter whose `uniform` flag is set, under its own name ("light.intensity" is
    // the member `intensity` of a uniform struct `light`). Colour parameters are display
    // colours, as the panel's picker shows them: they reach the shader as linear light
    // (linearFromDisplayColor), the one place where that happens.
    void setParams(const Params& params) const;

    // The files this program was built from, for hot reload.
    const std::vector<std::string>& files() const { return files_; }

    // For the uniform check (common/gl/uniform_check.hpp): the names of the active uniforms
    // ("light.intensity", "waveList[0].amplitude"; an array by its first element), whether
    // the program was drawn with (use()), and whether a setter was asked for a name.
    std::vector<std::string> activeUniforms() const;
    bool used() const { return used_; }
    bool setsUniform(const std::string& name) const { return locations_.count(name) > 0; }

  private:
    GLint location(const std::string& name) const;
    ProgramObject program_;
    std::vector<std::string> files_;
    mutable std::unordered_map<std::string, GLint> locations_;
    mutable bool used_ = false;
};

// Loads a chapter's programs from its shader folder and reloads them when a file changes.
class ShaderLibrary {
  public:
    // root: the shader folder (includes resolve against it too); chapterDir: <root>/<chapter id>.
    ShaderLibrary(std::string root, std::string chapterDir);

    // Loads <root>/vertex and <root>/fragment: names are relative to the shader root, so that
    // a chapter uses an earlier chapter's shaders by their folder ("02_reflection_refraction/
    // scene.vert") and the shared ones by "common/...". The reference stays valid across
    // reloads.
    // `defines` ("#define NAME VALUE" lines) make a variant (common/core/shader_source.hpp,
    // addDefines); loading the same files with the same defines again gives the same program,
    // so a chapter may ask for the variant its settings need in every frame.
    Program& load(const std::string& vertex, const std::string& fragment,
                  const std::string& defines = "");
    Program& load(const std::string& vertex, const std::string& fragment,
                  const ShaderDefines& defines) {
        return load(vertex, fragment, defines.text());
    }

    // Rebuilds every program whose files changed since it was built. A program that fails
    // keeps its last good version; the error is kept in lastError() until a good build.
    void reloadChanged();
    const std::string& lastError() const { return lastError_; }

    const std::string& root() const { return root_; }
    std::string path(const std::string& name) const;

    // Every program loaded so far, and a count that goes up whenever one is added or rebuilt.
    std::vector<const Program*> programs() const;
    unsigned revision() const { return revision_; }

  private:
    struct Entry {
        std::string vertex;
        std::string fragment;
        std::string defines;
        std::unique_ptr<Program> program;
        std::filesystem::file_time_type builtFrom;
        std::string error;  // of the last failed rebuild, until a good one
    };
    std::filesystem::file_time_type newestTime(const Program& program) const;
    std::string root_;
    std::string chapterDir_;
    std::vector<Entry> entries_;
    std::string lastError_;
    unsigned revision_ = 0;
};

}  // namespace water
