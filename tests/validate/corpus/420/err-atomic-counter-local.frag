#version 420 core
out vec4 color;

void main() {
  atomic_uint counter;
  color = vec4(1.0);
}
