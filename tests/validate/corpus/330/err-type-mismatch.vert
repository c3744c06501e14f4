#version 330 core
layout(location = 0) in vec3 aPosition;
uniform mat4 uMvp;

void main() {
  vec3 p = uMvp * vec4(aPosition, 1.0);
  gl_Position = vec4(p, 1.0);
}
