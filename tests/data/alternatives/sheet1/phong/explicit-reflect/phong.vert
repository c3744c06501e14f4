#version 330 core
// Alternative: gl_Position as uProjection * (uView * (uModel * p)), the world position recomputed separately.

layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;

uniform mat4 uModel;
uniform mat4 uView;
uniform mat4 uProjection;
uniform mat3 uNormalMatrix;

out vec3 vWorldPos;
out vec3 vWorldNormal;

void main() {
    vec4 p = vec4(aPosition, 1.0);
    gl_Position = uProjection * (uView * (uModel * p));
    vWorldPos = vec3(uModel * p);
    vWorldNormal = uNormalMatrix * aNormal;
}
