#version 100
precision mediump float;

uniform sampler2D uTexture;
uniform vec4 uTint;
varying vec2 vTexCoord;

void main() {
  vec4 texel = texture2D(uTexture, vTexCoord);
  if (texel.a < 0.01) discard;
  gl_FragColor = texel * uTint;
}
