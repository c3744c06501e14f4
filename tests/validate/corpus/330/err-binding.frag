#version 330 core
layout(binding = 1) uniform sampler2D uNormalMap;
in vec2 vUv;
out vec4 color;

void main() {
  color = texture(uNormalMap, vUv);
}
