#version 110
in vec3 position;
out vec3 color;

void main() {
  color = position * 0.5 + 0.5;
  gl_Position = vec4(position, 1.0);
}
