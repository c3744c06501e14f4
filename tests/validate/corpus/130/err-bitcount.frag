#version 130
flat in uint mask;
out vec4 color;

void main() {
  color = vec4(float(bitCount(mask)) / 32.0);
}
