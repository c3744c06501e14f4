#version 100
varying vec2 vUv;
uniform sampler2D uTex;

void main() {
  vec4 c = texture2D(uTex, vUv);
  gl_FragColor = c;
}
