out vec4 color;
#version 330 core

void main() {
  color = vec4(1.0);
}
