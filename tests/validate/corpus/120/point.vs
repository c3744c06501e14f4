#version 120
attribute vec3 position;
attribute float size;
uniform mat4 mvp;

void main() {
  gl_PointSize = size;
  gl_Position = mvp * vec4(position, 1.0);
}
