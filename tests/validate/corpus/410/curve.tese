#version 410 core
layout(isolines, equal_spacing) in;

vec4 bezier(float t) {
  float s = 1.0 - t;
  return s * s * s * gl_in[0].gl_Position + 3.0 * s * s * t * gl_in[1].gl_Position +
         3.0 * s * t * t * gl_in[2].gl_Position + t * t * t * gl_in[3].gl_Position;
}

void main() {
  gl_Position = bezier(gl_TessCoord.x);
}
