#version 330 core
// Student-style submission: writes the colour lit in the vertex shader.

in vec3 shadedColor;

layout(location = 0) out vec4 fragColor;

void main() {
    fragColor = vec4(shadedColor, 1.0);
}
