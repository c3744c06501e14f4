#version 420
layout(triangles) in;
layout(triangle_strip, max_vertices = 18) out;
uniform mat4 uFaces[6];
out vec3 gWorld;

void main() {
  for (int face = 0; face < 6; ++face) {
    gl_Layer = face;
    for (int i = 0; i < 3; ++i) {
      gWorld = gl_in[i].gl_Position.xyz;
      gl_Position = uFaces[face] * gl_in[i].gl_Position;
      EmitVertex();
    }
    EndPrimitive();
  }
}
