#version 330 core
// Student-style submission with one misconception: the light and view
// vectors are computed per vertex and interpolated, but the light vector is
// taken from the light to the surface.

layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;

uniform mat4 uModel;
uniform mat4 uView;
uniform mat4 uProjection;
uniform mat3 uNormalMatrix;
uniform vec3 uCameraPos;
uniform vec3 uLightPos;

out vec3 vLightDir;
out vec3 vViewDir;
out vec3 vNormal;

void main() {
    vec3 worldPos = vec3(uModel * vec4(aPosition, 1.0));
    vLightDir = worldPos - uLightPos;  // MISTAKE: reversed
    vViewDir = uCameraPos - worldPos;
    vNormal = uNormalMatrix * aNormal;
    gl_Position = uProjection * uView * vec4(worldPos, 1.0);
}
