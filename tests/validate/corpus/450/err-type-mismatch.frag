#version 450 core
layout(location = 0) in vec2 vUv;
layout(binding = 0) uniform sampler2D uTex;
layout(location = 0) out vec4 fragColor;

void main() {
  vec3 c = texture(uTex, vUv);
  fragColor = vec4(c, 1.0);
}
