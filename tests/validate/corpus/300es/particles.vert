#version 300 es
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec4 aColor;
uniform mat4 uMvp;
uniform float uPointScale;
out vec4 vColor;

void main() {
  vColor = aColor;
  gl_Position = uMvp * vec4(aPosition, 1.0);
  gl_PointSize = uPointScale / gl_Position.w;
}
