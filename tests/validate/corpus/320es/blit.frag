#version 320 es
precision mediump float;
uniform sampler2D uSource;
uniform highp samplerBuffer uWeights;
in vec2 vUv;
out vec4 color;

void main() {
  float w = texelFetch(uWeights, 0).r;
  color = texture(uSource, vUv) * w;
}
