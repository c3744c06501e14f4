#version 130
in vec2 uv;
out vec4 color;

float ring(vec2 p, float r) {
  return smoothstep(r - 0.01, r, length(p - 0.5));
}

void main() {
  color = vec4(ring(uv));
}
