#version 150
layout(location = 1) in vec3 aNormal;
out vec3 vNormal;

void main() {
  vNormal = aNormal;
  gl_Position = vec4(0.0);
}
