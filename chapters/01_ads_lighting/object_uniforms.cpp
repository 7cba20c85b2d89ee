#include "chapters/01_ads_lighting/object_uniforms.hpp"

namespace water {

void setModel(const Program& program, const glm::mat4& model) {
    program.set("model", model);
    program.set("normalMatrix", glm::mat4(normalMatrix(model)));
}

void setMaterial(const Program& program, const Material& material) {
    program.set("material.ambient", material.ambient);
    program.set("material.diffuse", material.diffuse);
    program.set("material.specular", material.specular);
    program.set("material.shininess", material.shininess);
}

}  // namespace water
