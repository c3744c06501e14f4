#version 440
layout(location = 0) in vec2 vUv;
layout(binding = 0) uniform sampler2D uBase;
layout(location = 0) out vec4 fragColor;

void main() {
  fragColor = texture(uBase, vUv);
}
