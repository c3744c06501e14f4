#version 460 core
layout(location = 0) in vec3 aPosition;
layout(location = 0) uniform mat4 uMvp;

void main() {
  gl_Position = uMvp ** vec4(aPosition, 1.0);
}
