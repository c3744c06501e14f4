#version 330 core
// Student-style submission: eye-space position and normal, and the uvs.

layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in vec2 aTexCoord;

uniform mat4 uModel;
uniform mat4 uView;
uniform mat4 uProjection;
uniform mat3 uNormalMatrix;

out vec3 vEyePos;
out vec3 vEyeNormal;
out vec2 vTexCoord;

void main() {
    vec4 eyePos = uView * (uModel * vec4(aPosition, 1.0));
    vEyePos = eyePos.xyz;
    vEyeNormal = mat3(uView) * (uNormalMatrix * aNormal);
    vTexCoord = aTexCoord;
    gl_Position = uProjection * eyePos;
}
