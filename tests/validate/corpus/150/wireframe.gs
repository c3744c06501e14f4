#version 150
layout(triangles) in;
layout(triangle_strip, max_vertices = 3) out;
noperspective out vec3 barycentric;

void main() {
  const vec3 corners[3] = vec3[3](vec3(1, 0, 0), vec3(0, 1, 0), vec3(0, 0, 1));
  for (int i = 0; i < gl_in.length(); ++i) {
    barycentric = corners[i];
    gl_Position = gl_in[i].gl_Position;
    EmitVertex();
  }
  EndPrimitive();
}
