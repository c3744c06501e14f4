#version 430
layout(vertices = 3) out;
layout(location = 0) in vec3 vNormal[];
layout(location = 0) out vec3 tcNormal[];

void main() {
  tcNormal[gl_InvocationID] = vNormal[gl_InvocationID];
  gl_out[gl_InvocationID].gl_Position = gl_in[gl_InvocationID].gl_Position;
  gl_TessLevelOuter[gl_InvocationID] = 4.0;
  gl_TessLevelInner[0] = 4.0;
}
