#version 460
layout(vertices = 2) out;

void main() {
  gl_TessLevelOuter[0] = vec2(1.0);
}
