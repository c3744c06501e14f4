#version 400
layout(triangles, invocations = 2) in;
layout(triangle_strip, max_vertices = 3) out;
uniform mat4 uEyes[2];

void main() {
  for (int i = 0; i < 3; ++i) {
    gl_Position = uEyes[gl_InvocationID] * gl_in[i].gl_Position;
    gl_Layer = gl_InvocationID;
    EmitVertex();
  }
  EndPrimitive();
}
