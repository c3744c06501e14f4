#version 320 es
layout(triangles, equal_spacing, ccw) in;
uniform highp mat4 uMvp;

void main() {
  highp vec4 p = gl_TessCoord.x * gl_in[0].gl_Position +
                 gl_TessCoord.y * gl_in[1].gl_Position +
                 gl_TessCoord.z * gl_in[2].gl_Position;
  gl_Position = uMvp * p;
}
