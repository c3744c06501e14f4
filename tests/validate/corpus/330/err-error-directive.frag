#version 330 core
#ifndef LIGHT_COUNT
#error LIGHT_COUNT must be defined
#endif
out vec4 color;

void main() {
  color = vec4(1.0);
}
