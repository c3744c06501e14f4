#version 410
shared float scratch[16];
out vec4 color;

void main() {
  color = vec4(scratch[0]);
}
