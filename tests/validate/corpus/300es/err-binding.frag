#version 300 es
precision mediump float;
layout(binding = 0) uniform sampler2D uTex;
in vec2 vUv;
out vec4 color;

void main() {
  color = texture(uTex, vUv);
}
