#version 420 core
layout(vertices = 3) out;
in vec2 vUv[];
out vec2 tcUv[];
uniform float uTessLevel;

void main() {
  tcUv[gl_InvocationID] = vUv[gl_InvocationID];
  gl_out[gl_InvocationID].gl_Position = gl_in[gl_InvocationID].gl_Position;
  barrier();
  if (gl_InvocationID == 0) {
    gl_TessLevelOuter[0] = gl_TessLevelOuter[1] = gl_TessLevelOuter[2] = uTessLevel;
    gl_TessLevelInner[0] = uTessLevel;
  }
}
