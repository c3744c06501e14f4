#version 330 core
out vec4 color;

void main(vec2 uv) {
  color = vec4(uv, 0.0, 1.0);
}
