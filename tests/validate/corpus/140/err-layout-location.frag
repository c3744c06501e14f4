#version 140
in vec3 vColor;
layout(location = 0) out vec4 fragColor;

void main() {
  fragColor = vec4(vColor, 1.0);
}
