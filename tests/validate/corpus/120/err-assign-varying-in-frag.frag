#version 120
varying vec3 color;

void main() {
  color = clamp(color, 0.0, 1.0);
  gl_FragColor = vec4(color, 1.0);
}
