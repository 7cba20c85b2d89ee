#include "common/gl/shader.hpp"

#include "common/core/color_space.hpp"
#include "common/gl/clip_distance.hpp"

#include <glm/gtc/type_ptr.hpp>

#include <algorithm>

namespace water {
namespace {

std::string infoLog(GLuint object, bool isProgram) {
    GLint length = 0;
    if (isProgram) {
        glGetProgramiv(object, GL_INFO_LOG_LENGTH, &length);
    } else {
        glGetShaderiv(object, GL_INFO_LOG_LENGTH, &length);
    }
    std::string log(static_cast<std::size_t>(std::max(length, 1)), '\0');
    if (isProgram) {
        glGetProgramInfoLog(object, length, nullptr, log.data());
    } else {
        glGetShaderInfoLog(object, length, nullptr, log.data());
    }
    log.resize(std::char_traits<char>::length(log.c_str()));
    return log;
}

// `text` is the source's own or, in the browser, its GLSL ES version.
ShaderObject compile(GLenum stage, const ShaderSource& source, const std::string& text) {
    ShaderObject shader(glCreateShader(stage));
    const char* chars = text.c_str();
    glShaderSource(shader.id(), 1, &chars, nullptr);
    glCompileShader(shader.id());
    GLint ok = GL_FALSE;
    glGetShaderiv(shader.id(), GL_COMPILE_STATUS, &ok);
    if (ok != GL_TRUE) {
        const std::string where = source.files.empty() ? "<source>" : source.files.front();
        std::string log = mapShaderLog(infoLog(shader.id(), false), source.files);
        throw ShaderError("compiling " + where + " failed:\n" + log);
    }
    return shader;
}

}  // namespace

Program Program::fromSources(const ShaderSource& vertex, const ShaderSource& fragment) {
#ifdef __EMSCRIPTEN__  // WebGL2 compiles GLSL ES 3.00 only
    const GlslEsProgram es = glslEs300(vertex, fragment);
    const ShaderObject vs = compile(GL_VERTEX_SHADER, vertex, es.vertex);
    const ShaderObject fs = compile(GL_FRAGMENT_SHADER, fragment, es.fragment);
#else
    const ShaderObject vs = compile(GL_VERTEX_SHADER, vertex, vertex.text);
    const ShaderObject fs = compile(GL_FRAGMENT_SHADER, fragment, fragment.text);
#endif
    Program program;
    program.program_ = ProgramObject(glCreateProgram());
    const GLuint id = program.program_.id();
    glAttachShader(id, vs.id());
    glAttachShader(id, fs.id());
    glLinkProgram(id);
    GLint ok = GL_FALSE;
    glGetProgramiv(id, GL_LINK_STATUS, &ok);
    glDetachShader(id, vs.id());
    glDetachShader(id, fs.id());
    if (ok != GL_TRUE) {
        const std::string names = (vertex.files.empty() ? "<vertex>" : vertex.files.front()) +
                                  " + " +
                                  (fragment.files.empty() ? "<fragment>" : fragment.files.front());
        throw ShaderError("linking " + names + " failed:\n" + infoLog(id, true));
    }
    program.files_ = vertex.files;
    program.files_.insert(program.files_.end(), fragment.files.begin(), fragment.files.end());
    return program;
}

Program Program::fromFiles(const std::string& vertexPath, const std::string& fragmentPath,
                           const std::string& includeRoot, const std::string& defines) {
    ShaderSource vertex = loadShaderSource(vertexPath, includeRoot);
    ShaderSource fragment = loadShaderSource(fragmentPath, includeRoot);
    addDefines(vertex, defines);
    addDefines(fragment, defines);
    return fromSources(vertex, fragment);
}

void Program::use() const {
    glUseProgram(program_.id());
    used_ = true;
#ifdef __EMSCRIPTEN__
    set(kClipDistanceSwitch, clipDistance0On());  // in WebGL2 the switch is a uniform
#endif
}

std::vector<std::string> Program::activeUniforms() const {
    GLint count = 0;
    GLint longest = 0;
    glGetProgramiv(program_.id(), GL_ACTIVE_UNIFORMS, &count);
    glGetProgramiv(program_.id(), GL_ACTIVE_UNIFORM_MAX_LENGTH, &longest);
    std::vector<std::string> names;
    std::vector<char> name(static_cast<std::size_t>(std::max(longest, 1)));
    for (GLint i = 0; i < count; ++i) {
        GLsizei length = 0;
        GLint size = 0;
        GLenum type = GL_NONE;
        glGetActiveUniform(program_.id(), static_cast<GLuint>(i), static_cast<GLsizei>(name.size()),
                           &length, &size, &type, name.data());
        names.emplace_back(name.data(), static_cast<std::size_t>(length));
    }
    return names;
}

GLint Program::location(const std::string& name) const {
    const auto it = locations_.find(name);
    if (it != locations_.end()) {
        return it->second;
    }
    const GLint loc = glGetUniformLocation(program_.id(), name.c_str());
    locations_.emplace(name, loc);
    return loc;
}

void Program::set(const std::string& name, float v) const {
    glUniform1f(location(name), v);
}
void Program::set(const std::string& name, int v) const {
    glUniform1i(location(name), v);
}
void Program::set(const std::string& name, bool v) const {
    glUniform1i(location(name), v ? 1 : 0);
}
void Program::set(const std::string& name, glm::vec2 v) const {
    glUniform2fv(location(name), 1, glm::value_ptr(v));
}
void Program::set(const std::string& name, glm::vec3 v) const {
    glUniform3fv(location(name), 1, glm::value_ptr(v));
}
void Program::set(const std::string& name, glm::vec4 v) const {
    glUniform4fv(location(name), 1, glm::value_ptr(v));
}
void Program::set(const std::string& name, const glm::mat4& v) const {
    glUniformMatrix4fv(location(name), 1, GL_FALSE, glm::value_ptr(v));
}

void Program::setTexture(const std::string& sampler, const Texture& texture, int unit) const {
    texture.bind(unit);
    set(sampler, unit);
}

void Program::setParams(const Params& params) const {
    for (const Param& p : params.all()) {
        if (!p.uniform) {
            continue;
        }
        switch (p.type) {
            case ParamType::Float:
                set(p.name, *std::get<float*>(p.target));
                break;
            case ParamType::Int:
                set(p.name, *std::get<int*>(p.target));
                break;
            case ParamType::Choice:
                set(p.name, std::get<ChoiceTarget>(p.target).index());
                break;
            case ParamType::Bool:
                set(p.name, *std::get<bool*>(p.target));
                break;
            case ParamType::Color:
                // A display colour (what the panel's picker shows) becomes the light it is.
                set(p.name, linearFromDisplayColor(*std::get<glm::vec3*>(p.target)));
                break;
        }
    }
}

ShaderLibrary::ShaderLibrary(std::string root, std::string chapterDir)
    : root_(std::move(root)), chapterDir_(std::move(chapterDir)) {}

std::string ShaderLibrary::path(const std::string& name) const {
    return root_ + "/" + name;
}

std::filesystem::file_time_type ShaderLibrary::newestTime(const Program& program) const {
    auto newest = std::filesystem::file_time_type::min();  // (the clock's epoch is not 1970)
    for (const std::string& file : program.files()) {
        std::error_code error;
        const auto time = std::filesystem::last_write_time(file, error);
        if (!error) {
            newest = std::max(newest, time);
        }
    }
    return newest;
}

Program& ShaderLibrary::load(const std::string& vertex, const std::string& fragment,
                             const std::string& defines) {
    for (Entry& entry : entries_) {
        if (entry.vertex == vertex && entry.fragment == fragment && entry.defines == defines) {
            return *entry.program;
        }
    }
    auto program =
        std::make_unique<Program>(Program::fromFiles(path(vertex), path(fragment), root_, defines));
    const auto built = newestTime(*program);
    entries_.push_back(Entry{vertex, fragment, defines, std::move(program), built, {}});
    ++revision_;
    return *entries_.back().program;
}

std::vector<const Program*> ShaderLibrary::programs() const {
    std::vector<const Program*> programs;
    for (const Entry& entry : entries_) {
        programs.push_back(entry.program.get());
    }
    return programs;
}

void ShaderLibrary::reloadChanged() {
    lastError_.clear();
    for (Entry& entry : entries_) {
        const auto newest = newestTime(*entry.program);
        if (newest != entry.builtFrom) {
            entry.builtFrom = newest;
            try {
                *entry.program = Program::fromFiles(path(entry.vertex), path(entry.fragment), root_,
                                                    entry.defines);
                entry.error.clear();
                ++revision_;
            } catch (const ShaderError& error) {
                entry.error = error.what();  // the last good program stays in use
            }
        }
        lastError_ += entry.error;
    }
}

}  // namespace water
