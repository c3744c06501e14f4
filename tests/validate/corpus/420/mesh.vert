#version 420
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec4 aColor;
layout(std140, binding = 0) uniform Transforms {
  mat4 model;
  mat4 viewProjection;
} uT;
out vec4 vColor;

void main() {
  vColor = aColor;
  gl_Position = uT.viewProjection * uT.model * vec4(aPosition, 1.0);
}
