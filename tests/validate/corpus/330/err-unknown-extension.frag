#version 330 core
#extension GL_ARB_magic_shading : require
out vec4 color;

void main() {
  color = vec4(1.0);
}
