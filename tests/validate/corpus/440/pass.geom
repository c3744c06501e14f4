#version 440
layout(triangles) in;
layout(triangle_strip, max_vertices = 3) out;
layout(location = 0) in vec2 vUv[];
layout(location = 0) out vec2 gUv;

void main() {
  for (int i = 0; i < 3; ++i) {
    gUv = vUv[i];
    gl_Position = gl_in[i].gl_Position;
    EmitVertex();
  }
}
