#version 110
uniform sampler2D tex;
varying vec2 uv;

void main() {
  gl_FragColor = texture(tex, uv);
}
