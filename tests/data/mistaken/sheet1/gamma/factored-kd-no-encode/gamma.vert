#version 330 core
// Student-style submission: world-space position and normal, and the uvs.

layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in vec2 aTexCoord;

uniform mat4 uModel;
uniform mat4 uView;
uniform mat4 uProjection;
uniform mat3 uNormalMatrix;

out vec3 vPos;
out vec3 vNormal;
out vec2 vUv;

void main() {
    vec4 world = uModel * vec4(aPosition, 1.0);
    vPos = world.xyz;
    vNormal = uNormalMatrix * aNormal;
    vUv = aTexCoord;
    gl_Position = uProjection * uView * world;
}
