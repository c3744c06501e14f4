#version 400
uniform image2D uTarget;
out vec4 color;

void main() {
  color = vec4(1.0);
}
