#version 330 core
// Alternative: passes the unnormalised vectors uLightPos - P and uCameraPos - P (affine in P, so interpolation is exact).

layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;

uniform mat4 uModel;
uniform mat4 uView;
uniform mat4 uProjection;
uniform mat3 uNormalMatrix;
uniform vec3 uCameraPos;
uniform vec3 uLightPos;

out vec3 vToLight;
out vec3 vToEye;
out vec3 vNormal;

void main() {
    vec4 worldPos = uModel * vec4(aPosition, 1.0);
    vToLight = uLightPos - worldPos.xyz;
    vToEye = uCameraPos - worldPos.xyz;
    vNormal = uNormalMatrix * aNormal;  // normalised per fragment
    gl_Position = uProjection * uView * worldPos;
}
