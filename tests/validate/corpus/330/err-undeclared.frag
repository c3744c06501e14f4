#version 330 core
in vec3 vNormal;
uniform vec3 uLightDir;
out vec4 fragColor;

void main() {
  vec3 N = normalize(vNormal);
  float d = max(dot(N, uLightDir), 0.0);
  fragColor = vec4(vec3(d) * uKd, 1.0);
}
