#version 120
attribute vec3 position;
flat varying vec3 faceColor;

void main() {
  faceColor = position;
  gl_Position = vec4(position, 1.0);
}
