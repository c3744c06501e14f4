#version 330 core
// Alternative: the output written component-wise instead of with one vec4 constructor.

in vec3 vColor;

layout(location = 0) out vec4 fragColor;

void main() {
    fragColor.rgb = vColor;
    fragColor.a = 1.0;
}
