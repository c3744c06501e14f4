#version 330 core
layout(location = 0) in vec3 aPosition;

void main() {
  if (aPosition.x > 0.0) {
    gl_Position = vec4(aPosition, 1.0);
  } else {
    gl_Position = vec4(0.0);
}
