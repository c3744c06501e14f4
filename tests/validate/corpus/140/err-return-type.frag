#version 140
out vec4 color;

vec3 shade(float x) {
  return vec4(x);
}

void main() {
  color = vec4(shade(0.5), 1.0);
}
