#version 330 core
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
uniform mat4 uModel;
uniform mat4 uViewProjection;
void main() {
  // TODO 1: pass the world position, the normal and the light's clip position on.
  gl_Position = uViewProjection * uModel * vec4(aPosition, 1.0);
}
