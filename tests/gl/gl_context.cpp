#include "gl_context.hpp"

#include "common/app/window.hpp"
#include "common/gl/gl_objects.hpp"
#include "common/gl/mesh.hpp"

#include <memory>
#include <stdexcept>

namespace water::test {

void requireGlContext() {
    // One context for the whole test process; it lives until the process ends.
    static const std::unique_ptr<Window> window =
        std::make_unique<Window>(64, 64, "water tests", false);
}

std::string shaderRoot() {
    return WATER_SHADER_DIR;
}

std::vector<glm::vec4> evaluateGlsl(
    const std::string& include, const std::string& body,
    const std::vector<std::vector<glm::vec4>>& inputs, const std::string& declarations,
    const std::function<void(const Program&, int firstFreeUnit)>& bind) {
    requireGlContext();
    if (inputs.empty() || inputs.front().empty()) {
        throw std::invalid_argument("evaluateGlsl needs at least one input case");
    }
    const int count = static_cast<int>(inputs.front().size());
    const int width = std::min(count, 256);
    const int height = (count + width - 1) / width;

    std::string fragment = "#version 330 core\n#include \"" + include + "\"\n";
    for (std::size_t k = 0; k < inputs.size(); ++k) {
        fragment += "uniform sampler2D input" + std::to_string(k) + ";\n";
    }
    fragment +=
        declarations +
        "\nout vec4 fragResult;\nvoid main() {\n    ivec2 texel = ivec2(gl_FragCoord.xy);\n";
    for (std::size_t k = 0; k < inputs.size(); ++k) {
        fragment += "    vec4 in" + std::to_string(k) + " = texelFetch(input" + std::to_string(k) +
                    ", texel, 0);\n";
    }
    fragment += "    vec4 result = vec4(0.0);\n    " + body + "\n    fragResult = result;\n}\n";

    const std::string root = shaderRoot();
    const Program program = Program::fromSources(
        loadShaderSource(root + "/common/fullscreen.vert", root),
        shaderSourceFromText("<parity test of " + include + ">", fragment, root));

    std::vector<Texture> textures;
    for (const auto& input : inputs) {
        std::vector<glm::vec4> padded(input);
        padded.resize(static_cast<std::size_t>(width * height), glm::vec4(0.0f));
        textures.push_back(makeTexture2D(width, height, 4, padded.data(), GL_FLOAT));
        textures.back().setSampling(GL_NEAREST, GL_CLAMP_TO_EDGE);
    }
    Framebuffer target(GL_RGBA32F);
    target.resize(width, height);
    target.bind();
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_BLEND);
    program.use();
    for (std::size_t k = 0; k < textures.size(); ++k) {
        textures[k].bind(static_cast<int>(k));
        program.set("input" + std::to_string(k), static_cast<int>(k));
    }
    if (bind) {
        bind(program, static_cast<int>(textures.size()));
    }
    const FullscreenTriangle triangle;
    triangle.draw();

    std::vector<glm::vec4> result(static_cast<std::size_t>(width * height));
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glReadPixels(0, 0, width, height, GL_RGBA, GL_FLOAT, result.data());
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    if (const GLenum error = glGetError(); error != GL_NO_ERROR) {
        throw std::runtime_error("OpenGL error " + std::to_string(error) + " in evaluateGlsl");
    }
    result.resize(static_cast<std::size_t>(count));
    return result;
}

Framebuffer drawHeightMap(const Texture& volume, int width, int height, float sliceCoordinate) {
    requireGlContext();
    const std::string root = shaderRoot();
    const Program program = Program::fromFiles(root + "/common/fullscreen.vert",
                                               root + "/06_fresnel_fog/height_map.frag", root);
    Framebuffer map(GL_R32F);
    map.resize(width, height);
    map.color().setSampling(GL_LINEAR, GL_REPEAT);
    map.bind();
    glDisable(GL_DEPTH_TEST);
    program.use();
    volume.bind(0);
    program.set("heightVolume", 0);
    program.set("sliceCoordinate", sliceCoordinate);
    program.set("mapSize", glm::vec2(static_cast<float>(width), static_cast<float>(height)));
    const FullscreenTriangle triangle;
    triangle.draw();
    glEnable(GL_DEPTH_TEST);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    return map;
}

}  // namespace water::test
