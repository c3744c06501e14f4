#version 460
layout(pentagons) in;

void main() {
  gl_Position = vec4(gl_TessCoord, 1.0);
}
