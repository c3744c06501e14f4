#version 410 core
layout(std140, binding = 0) uniform Camera {
  mat4 viewProjection;
};
layout(location = 0) in vec3 aPosition;

void main() {
  gl_Position = viewProjection * vec4(aPosition, 1.0);
}
