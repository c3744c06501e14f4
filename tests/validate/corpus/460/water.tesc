#version 460 core
layout(vertices = 4) out;
layout(location = 0) uniform float uLevel;

void main() {
  gl_out[gl_InvocationID].gl_Position = gl_in[gl_InvocationID].gl_Position;
  if (gl_InvocationID == 0) {
    gl_TessLevelInner[0] = gl_TessLevelInner[1] = uLevel;
    gl_TessLevelOuter[0] = gl_TessLevelOuter[1] = uLevel;
    gl_TessLevelOuter[2] = gl_TessLevelOuter[3] = uLevel;
  }
}
