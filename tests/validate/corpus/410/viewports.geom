#version 410
layout(triangles) in;
layout(triangle_strip, max_vertices = 12) out;

void main() {
  for (int vp = 0; vp < 4; ++vp) {
    for (int i = 0; i < 3; ++i) {
      gl_ViewportIndex = vp;
      gl_Position = gl_in[i].gl_Position;
      EmitVertex();
    }
    EndPrimitive();
  }
}
