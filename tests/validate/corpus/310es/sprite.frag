#version 310 es
precision mediump float;
in vec2 vUv;
layout(binding = 0) uniform mediump sampler2D uAtlas;
out vec4 color;

void main() {
  color = texture(uAtlas, vUv);
}
