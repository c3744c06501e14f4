#version 140
in vec2 uv;
out vec4 color;

void main() {
  float d = length(uv - 0.5);
  float d = 1.0 - d;
  color = vec4(d);
}
