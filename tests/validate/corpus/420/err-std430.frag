#version 420 core
layout(std430, binding = 0) buffer Data {
  vec4 colors[];
};
out vec4 color;

void main() {
  color = colors[0];
}
