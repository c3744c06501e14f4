#version 330 core
// Student-style submission: eye space, the direction to the light worked
// out per vertex.

layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;

uniform mat4 uModel;
uniform mat4 uView;
uniform mat4 uProjection;
uniform mat3 uNormalMatrix;
uniform vec3 uLightPos;

out vec3 vPosEye;
out vec3 vNormalEye;
out vec3 vToLight;

void main() {
    vec4 posEye = uView * (uModel * vec4(aPosition, 1.0));
    vPosEye = posEye.xyz;
    vNormalEye = mat3(uView) * uNormalMatrix * aNormal;
    vec3 lightEye = (uView * vec4(uLightPos, 1.0)).xyz;
    vToLight = normalize(lightEye - posEye.xyz);  // MISTAKE: a direction, interpolated
    gl_Position = uProjection * posEye;
}
