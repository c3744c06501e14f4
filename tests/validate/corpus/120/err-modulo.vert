#version 120
attribute float index;

void main() {
  int i = int(index) % 4;
  gl_Position = vec4(float(i));
}
