#version 330 core
in vec3 direction;
uniform samplerCube skyBox;
out vec4 fragColor;

void main() {
    fragColor = vec4(texture(skyBox, direction).rgb, 1.0);
}
