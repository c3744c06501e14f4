#version 100
precision mediump float;
varying vec2 vUv;
uniform sampler2D uTex;

void main() {
  gl_FragColor = texture(uTex, vUv);
}
