#version 440 core
layout(vertices = 4) out;

void main() {
  gl_out[gl_InvocationID].gl_Position = gl_in[gl_InvocationID].gl_Position;
  gl_TessLevelInner[0] = 8.0;
  gl_TessLevelInner[1] = 8.0;
  for (int i = 0; i < 4; ++i) gl_TessLevelOuter[i] = 8.0;
}
