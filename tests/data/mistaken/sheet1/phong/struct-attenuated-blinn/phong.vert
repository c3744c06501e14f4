#version 330 core
// Student-style submission: eye-space position and normal for the
// fragment shader.

layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;

uniform mat4 uModel;
uniform mat4 uView;
uniform mat4 uProjection;
uniform mat3 uNormalMatrix;

out vec3 vPosEye;
out vec3 vNormalEye;

void main() {
    vec4 posEye = uView * (uModel * vec4(aPosition, 1.0));
    vPosEye = posEye.xyz;
    vNormalEye = mat3(uView) * uNormalMatrix * aNormal;
    gl_Position = uProjection * posEye;
}
