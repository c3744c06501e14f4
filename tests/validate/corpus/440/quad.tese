#version 440 core
layout(quads, equal_spacing, ccw) in;
uniform mat4 uMvp;

void main() {
  vec4 a = mix(gl_in[0].gl_Position, gl_in[1].gl_Position, gl_TessCoord.x);
  vec4 b = mix(gl_in[3].gl_Position, gl_in[2].gl_Position, gl_TessCoord.x);
  gl_Position = uMvp * mix(a, b, gl_TessCoord.y);
}
