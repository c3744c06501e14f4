#version 440 core
layout(location = 0) in vec3 vNormal;
layout(location = 0) out vec4 fragColor;

void main() {
  fragColor = vec4(encode_normal(vNormal), 1.0);
}
