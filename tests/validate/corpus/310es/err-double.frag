#version 310 es
precision highp float;
out vec4 color;

void main() {
  double d = 1.0;
  color = vec4(float(d));
}
