#version 440
layout(vertices = 3) out;
layout(vertices = 4) out;

void main() {
  gl_out[gl_InvocationID].gl_Position = gl_in[gl_InvocationID].gl_Position;
}
