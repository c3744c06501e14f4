#version 330 core
// A phong solution that is right except for one shortcut in the fragment
// shader (see phong.frag); the vertex shader is the model solution's.

layout(location = 0) in vec3 aPosition;  // object space
layout(location = 1) in vec3 aNormal;    // object space, unit length

uniform mat4 uModel;
uniform mat4 uView;
uniform mat4 uProjection;
uniform mat3 uNormalMatrix;

out vec3 vWorldPos;
out vec3 vWorldNormal;

void main() {
    vec4 worldPos = uModel * vec4(aPosition, 1.0);
    vWorldPos = worldPos.xyz;
    vWorldNormal = uNormalMatrix * aNormal;
    gl_Position = uProjection * uView * worldPos;
}
