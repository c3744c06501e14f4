#version 330 core
in vec2 vUv;
out vec4 color;

void main() {
  color = vec4(vUv.xyz, 1.0);
}
