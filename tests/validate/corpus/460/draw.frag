#version 460 core
layout(location = 0) in flat uint vDraw;
layout(location = 0) out vec4 fragColor;

vec3 hash_color(uint x) {
  x ^= x >> 16u;
  x *= 0x7feb352du;
  x ^= x >> 15u;
  return vec3(x & 255u, (x >> 8u) & 255u, (x >> 16u) & 255u) / 255.0;
}

void main() {
  fragColor = vec4(hash_color(vDraw), 1.0);
}
