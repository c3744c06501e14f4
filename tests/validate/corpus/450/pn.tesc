#version 450
layout(vertices = 3) out;
layout(location = 0) in vec3 vNormal[];
layout(location = 0) out vec3 tcNormal[];
layout(location = 1) patch out vec3 pCenter;

void main() {
  tcNormal[gl_InvocationID] = vNormal[gl_InvocationID];
  gl_out[gl_InvocationID].gl_Position = gl_in[gl_InvocationID].gl_Position;
  if (gl_InvocationID == 0) {
    pCenter = (gl_in[0].gl_Position.xyz + gl_in[1].gl_Position.xyz + gl_in[2].gl_Position.xyz) / 3.0;
    gl_TessLevelOuter[0] = gl_TessLevelOuter[1] = gl_TessLevelOuter[2] = 3.0;
    gl_TessLevelInner[0] = 3.0;
  }
}
