#version 110
uniform vec4 color;

void shade() {
  gl_FragColor = color;
}
