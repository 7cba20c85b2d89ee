#include "chapters/01_ads_lighting/lighting.hpp"

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include <cmath>
#include <stdexcept>
#include <string>

namespace water {

const std::vector<Material>& materialPresets() {
    // The widely reprinted OpenGL material table (McReynolds & Blythe, "Advanced Graphics
    // Programming Using OpenGL"); shininess there is a fraction of 128.
    static const std::vector<Material> presets = {
        {"gold",
         {0.24725f, 0.1995f, 0.0745f},
         {0.75164f, 0.60648f, 0.22648f},
         {0.628281f, 0.555802f, 0.366065f},
         0.4f * 128.0f},
        {"silver",
         {0.19225f, 0.19225f, 0.19225f},
         {0.50754f, 0.50754f, 0.50754f},
         {0.508273f, 0.508273f, 0.508273f},
         0.4f * 128.0f},
        {"bronze",
         {0.2125f, 0.1275f, 0.054f},
         {0.714f, 0.4284f, 0.18144f},
         {0.393548f, 0.271906f, 0.166721f},
         0.2f * 128.0f},
        {"copper",
         {0.19125f, 0.0735f, 0.0225f},
         {0.7038f, 0.27048f, 0.0828f},
         {0.256777f, 0.137622f, 0.086014f},
         0.1f * 128.0f},
        {"jade",
         {0.135f, 0.2225f, 0.1575f},
         {0.54f, 0.89f, 0.63f},
         {0.316228f, 0.316228f, 0.316228f},
         0.1f * 128.0f},
        {"pearl",
         {0.25f, 0.20725f, 0.20725f},
         {1.0f, 0.829f, 0.829f},
         {0.296648f, 0.296648f, 0.296648f},
         0.088f * 128.0f},
        {"ruby",
         {0.1745f, 0.01175f, 0.01175f},
         {0.61424f, 0.04136f, 0.04136f},
         {0.727811f, 0.626959f, 0.626959f},
         0.6f * 128.0f},
        {"emerald",
         {0.0215f, 0.1745f, 0.0215f},
         {0.07568f, 0.61424f, 0.07568f},
         {0.633f, 0.727811f, 0.633f},
         0.6f * 128.0f},
        {"chrome",
         {0.25f, 0.25f, 0.25f},
         {0.4f, 0.4f, 0.4f},
         {0.774597f, 0.774597f, 0.774597f},
         0.6f * 128.0f},
        {"obsidian",
         {0.05375f, 0.05f, 0.06625f},
         {0.18275f, 0.17f, 0.22525f},
         {0.332741f, 0.328634f, 0.346435f},
         0.3f * 128.0f},
    };
    return presets;
}

const Material& materialPreset(std::string_view name) {
    for (const Material& m : materialPresets()) {
        if (m.name == name) {
            return m;
        }
    }
    throw std::out_of_range("no material preset named '" + std::string(name) + "'");
}

glm::mat3 normalMatrix(const glm::mat4& model) {
    return glm::transpose(glm::inverse(glm::mat3(model)));
}

glm::vec3 ambientTerm(glm::vec3 globalAmbient, glm::vec3 ka) {
    return globalAmbient * ka;
}

glm::vec3 diffuseTerm(glm::vec3 lightColor, glm::vec3 kd, glm::vec3 n, glm::vec3 toLight) {
    return lightColor * kd * std::max(glm::dot(n, toLight), 0.0f);
}

float phongSpecular(glm::vec3 n, glm::vec3 toLight, glm::vec3 toViewer, float shininess) {
    if (glm::dot(n, toLight) <= 0.0f) {
        return 0.0f;  // no highlight on the side facing away from the light
    }
    const glm::vec3 r = glm::reflect(-toLight, n);
    return std::pow(std::max(glm::dot(r, toViewer), 0.0f), shininess);
}

float blinnPhongSpecular(glm::vec3 n, glm::vec3 toLight, glm::vec3 toViewer, float shininess) {
    if (glm::dot(n, toLight) <= 0.0f) {
        return 0.0f;
    }
    const glm::vec3 h = glm::normalize(toLight + toViewer);
    return std::pow(std::max(glm::dot(n, h), 0.0f), shininess);
}

glm::vec3 specularTerm(glm::vec3 lightColor, glm::vec3 ks, float factor) {
    return lightColor * ks * factor;
}

}  // namespace water
