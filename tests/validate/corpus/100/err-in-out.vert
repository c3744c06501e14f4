#version 100
in vec3 aPosition;
uniform mat4 uMvp;

void main() {
  gl_Position = uMvp * vec4(aPosition, 1.0);
}
