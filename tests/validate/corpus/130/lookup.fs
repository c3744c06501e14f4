#version 130
uniform usampler2D uIds;
uniform sampler1D uPalette;
in vec2 vUv;
out vec4 color;

void main() {
  uint id = texture(uIds, vUv).r;
  int count = textureSize(uPalette, 0);
  float u = (float(id % uint(count)) + 0.5) / float(count);
  color = texture(uPalette, u);
}
