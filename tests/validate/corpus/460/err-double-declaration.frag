#version 460 core
layout(location = 0) out vec4 fragColor;
layout(location = 0) out vec4 fragColor;

void main() {
  fragColor = vec4(1.0);
}
