#version 100
attribute vec2 aPosition;

void main() {
  float z = 0;
  gl_Position = vec4(aPosition, z, 1.0);
}
