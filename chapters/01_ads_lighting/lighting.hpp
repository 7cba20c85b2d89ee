// ADS (ambient, diffuse, specular) lighting: the C++ twin of shaders/01_ads_lighting/lighting.glsl.
// Chapter 01 teaches it; every later chapter lights its scene with it. The GLSL versions are
// tested against these functions on the real driver (tests/gl/test_parity_lighting.cpp).
#pragma once

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include <string_view>
#include <vector>

namespace water {

// A material as in the classic published tables: reflection coefficients per colour channel
// for each term, and the specular exponent (shininess).
struct Material {
    std::string_view name;
    glm::vec3 ambient;
    glm::vec3 diffuse;
    glm::vec3 specular;
    float shininess;
};

// gold, silver, jade, pearl, ... (lower-case names, used by --set).
const std::vector<Material>& materialPresets();
const Material& materialPreset(std::string_view name);  // throws std::out_of_range

// The matrix that takes object-space normals to world space: the inverse transpose of the
// model matrix's upper 3x3. The model matrix itself would tilt normals under non-uniform
// scaling; for rotations (and uniform scaling) the two agree up to length.
glm::mat3 normalMatrix(const glm::mat4& model);

// I_ambient = I_global * k_a
glm::vec3 ambientTerm(glm::vec3 globalAmbient, glm::vec3 ka);

// I_diffuse = I_light * k_d * max(N.L, 0); n and toLight are unit vectors.
glm::vec3 diffuseTerm(glm::vec3 lightColor, glm::vec3 kd, glm::vec3 n, glm::vec3 toLight);

// Phong: max(R.V, 0)^alpha with R = reflect(-L, N). Zero where the light is behind the surface.
float phongSpecular(glm::vec3 n, glm::vec3 toLight, glm::vec3 toViewer, float shininess);

// Blinn-Phong: max(N.H, 0)^alpha with H = normalize(L + V). Zero where the light is behind.
float blinnPhongSpecular(glm::vec3 n, glm::vec3 toLight, glm::vec3 toViewer, float shininess);

// I_specular = I_light * k_s * factor
glm::vec3 specularTerm(glm::vec3 lightColor, glm::vec3 ks, float factor);

}  // namespace water
