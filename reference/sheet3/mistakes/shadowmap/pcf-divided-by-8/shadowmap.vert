#version 330 core
// Sheet 3, task "shadowmap": reference vertex shader.
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;

uniform mat4 uModel;
uniform mat4 uViewProjection;
uniform mat3 uNormalMatrix;
uniform mat4 uLightViewProjection;

out vec3 vWorld;
out vec3 vNormal;
out vec4 vLightClip;

void main() {
    vec4 world = uModel * vec4(aPosition, 1.0);
    vWorld = world.xyz;
    vNormal = uNormalMatrix * aNormal;
    vLightClip = uLightViewProjection * world;
    gl_Position = uViewProjection * world;
}
