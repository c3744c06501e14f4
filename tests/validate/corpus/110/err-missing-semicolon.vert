#version 110
uniform mat4 mvp;
attribute vec4 vertex;

void main() {
  vec4 p = mvp * vertex
  gl_Position = p;
}
