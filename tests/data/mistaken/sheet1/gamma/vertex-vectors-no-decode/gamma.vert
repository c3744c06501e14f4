#version 330 core
// Student-style submission: light and view vectors from the vertex shader.

layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in vec2 aTexCoord;

uniform mat4 uModel;
uniform mat4 uView;
uniform mat4 uProjection;
uniform mat3 uNormalMatrix;
uniform vec3 uCameraPos;
uniform vec3 uLightPos;

out vec3 toLight;
out vec3 toCamera;
out vec3 normal;
out vec2 uv;

void main() {
    vec4 world = uModel * vec4(aPosition, 1.0);
    toLight = uLightPos - world.xyz;
    toCamera = uCameraPos - world.xyz;
    normal = uNormalMatrix * aNormal;
    uv = aTexCoord;
    gl_Position = uProjection * uView * world;
}
