#version 120
uniform vec4 color;

void main() {
  vec3 rgb = color;
  gl_FragColor = vec4(rgb, 1.0);
}
