#version 440
layout(location = 0, component = 3) in vec2 aUv;

void main() {
  gl_Position = vec4(aUv, 0.0, 1.0);
}
