#version 330 core
// A debug inset: shows a texture with a thin white frame.
in vec2 uv;
uniform sampler2D image;
uniform vec2 sizeInPixels;
out vec4 fragColor;

void main() {
    vec2 pixel = uv * sizeInPixels;
    bool frame = min(pixel.x, pixel.y) < 2.0 || min(sizeInPixels.x - pixel.x, sizeInPixels.y - pixel.y) < 2.0;
    fragColor = frame ? vec4(1.0) : vec4(texture(image, uv).rgb, 1.0);
}
