#version 120
uniform float scale;
attribute vec3 position;

void main() {
  scale = 2.0;
  gl_Position = vec4(position * scale, 1.0);
}
