#version 330
uniform double uScale;
out vec4 color;

void main() {
  color = vec4(float(uScale));
}
