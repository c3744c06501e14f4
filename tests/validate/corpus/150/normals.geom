#version 150 core
// Draws each vertex normal as a short line.
layout(triangles) in;
layout(line_strip, max_vertices = 6) out;

in VertexData {
  vec3 normal;
  vec3 worldPos;
} gs_in[];

uniform mat4 uViewProjection;
uniform float uLength;

void main() {
  for (int i = 0; i < 3; ++i) {
    vec3 p = gs_in[i].worldPos;
    gl_Position = uViewProjection * vec4(p, 1.0);
    EmitVertex();
    gl_Position = uViewProjection * vec4(p + normalize(gs_in[i].normal) * uLength, 1.0);
    EmitVertex();
    EndPrimitive();
  }
}
