#version 140
in vec3 worldNormal;
uniform vec3 sunDirection;
out vec4 outColor;

void main() {
  float light = 0.5 + 0.5 * dot(normalize(worldNormal), sunDirection);
  outColor = vec4(vec3(light), 1.0);
}
