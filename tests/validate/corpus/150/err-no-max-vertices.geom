#version 150
layout(triangles) in;
layout(triangle_strip) out;

void main() {
  for (int i = 0; i < 3; ++i) {
    gl_Position = gl_in[i].gl_Position;
    EmitVertex();
  }
}
