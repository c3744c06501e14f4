#version 330 core
uniform float uGamma;
const float kInverseGamma = 1.0 / uGamma;
out vec4 color;

void main() {
  color = vec4(pow(vec3(0.5), vec3(kInverseGamma)), 1.0);
}
