#version 460 core
layout(quads, equal_spacing, ccw) in;
layout(location = 0) uniform mat4 uMvp;
layout(location = 1) uniform float uTime;
layout(location = 0) out float teWave;

void main() {
  vec4 a = mix(gl_in[0].gl_Position, gl_in[1].gl_Position, gl_TessCoord.x);
  vec4 b = mix(gl_in[3].gl_Position, gl_in[2].gl_Position, gl_TessCoord.x);
  vec4 p = mix(a, b, gl_TessCoord.y);
  teWave = sin(p.x * 4.0 + uTime) * cos(p.z * 3.0 + uTime * 0.7);
  p.y += 0.1 * teWave;
  gl_Position = uMvp * p;
}
