#version 310 es
layout(location = 0) in vec4 aPosition;
uniform mat4 uMvp;

void main() {
  gl_Position = uMVP * aPosition;
}
