#version 130
in vec3 aPosition;
in vec3 aNormal;
uniform mat4 uMvp;
uniform mat3 uNormalMatrix;
out vec3 vNormal;

void main() {
  vNormal = uNormalMatrix * aNormal;
  gl_Position = uMvp * vec4(aPosition, 1.0);
}
