#version 400 core
layout(vertices = 4) out;
in vec2 vGrid[];
out vec2 tcGrid[];
uniform vec3 uCamera;

float level(vec4 a, vec4 b) {
  float d = distance(uCamera, (a.xyz + b.xyz) * 0.5);
  return clamp(64.0 / d, 1.0, 64.0);
}

void main() {
  tcGrid[gl_InvocationID] = vGrid[gl_InvocationID];
  gl_out[gl_InvocationID].gl_Position = gl_in[gl_InvocationID].gl_Position;
  if (gl_InvocationID == 0) {
    gl_TessLevelOuter[0] = level(gl_in[3].gl_Position, gl_in[0].gl_Position);
    gl_TessLevelOuter[1] = level(gl_in[0].gl_Position, gl_in[1].gl_Position);
    gl_TessLevelOuter[2] = level(gl_in[1].gl_Position, gl_in[2].gl_Position);
    gl_TessLevelOuter[3] = level(gl_in[2].gl_Position, gl_in[3].gl_Position);
    gl_TessLevelInner[0] = max(gl_TessLevelOuter[1], gl_TessLevelOuter[3]);
    gl_TessLevelInner[1] = max(gl_TessLevelOuter[0], gl_TessLevelOuter[2]);
  }
}
