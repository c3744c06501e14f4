#version 110
uniform uint count;

void main() {
  gl_Position = vec4(float(count));
}
