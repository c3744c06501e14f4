#version 330 core
// Student-style submission: world-space position and normal for the
// fragment shader.

layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;

uniform mat4 uModel;
uniform mat4 uView;
uniform mat4 uProjection;
uniform mat3 uNormalMatrix;

out vec3 vPos;
out vec3 vNrm;

void main() {
    vec4 w = uModel * vec4(aPosition, 1.0);
    vPos = w.xyz;
    vNrm = uNormalMatrix * aNormal;
    gl_Position = uProjection * uView * w;
}
