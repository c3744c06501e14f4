#version 450 core
layout(triangles) in;
layout(triangle_strip, max_vertices = 3) out;
in gl_PerVertex {
  vec4 gl_Position;
  float gl_CullDistance[1];
} gl_in[];
layout(location = 0) in vec3 vColor[];
layout(location = 0) out vec3 gColor;

void main() {
  if (gl_in[0].gl_CullDistance[0] < 0.0 && gl_in[1].gl_CullDistance[0] < 0.0 &&
      gl_in[2].gl_CullDistance[0] < 0.0)
    return;
  for (int i = 0; i < 3; ++i) {
    gColor = vColor[i];
    gl_Position = gl_in[i].gl_Position;
    EmitVertex();
  }
}
