#version 330 core
// Alternative: same as the reference (the difference is in the vertex shader).

in vec3 vColor;

layout(location = 0) out vec4 fragColor;

void main() {
    fragColor = vec4(vColor, 1.0);
}
