#version 330 core
// The sky: the cube map in the direction of view. One step is a function that a later chapter
// may change (its sky.frag defines it under SKY_ALONG_VIEW, then includes this file):
//
//   vec3 skyAlongView(vec3 skyColor, vec3 direction)
//       what lies between the camera and the sky does to its colour (chapter 06: fog).
in vec3 direction;
uniform samplerCube skyBox;
out vec4 fragColor;

#ifndef SKY_ALONG_VIEW
vec3 skyAlongView(vec3 skyColor, vec3 direction) {
    return skyColor;
}
#endif

void main() {
    fragColor = vec4(skyAlongView(texture(skyBox, direction).rgb, direction), 1.0);
}
