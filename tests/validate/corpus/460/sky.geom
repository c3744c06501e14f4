#version 460
layout(triangles) in;
layout(triangle_strip, max_vertices = 3) out;
layout(location = 0) out vec3 gDirection;

void main() {
  for (int i = 0; i < 3; ++i) {
    gDirection = gl_in[i].gl_Position.xyz;
    gl_Position = gl_in[i].gl_Position.xyww;
    EmitVertex();
  }
  EndPrimitive();
}
