#version 330 core
// Alternative: normals with transpose(inverse(mat3(uModel))) computed in the shader; one combined MVP matrix.

layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;

uniform mat4 uModel;
uniform mat4 uView;
uniform mat4 uProjection;

out vec3 vWorldPos;
out vec3 vWorldNormal;

void main() {
    mat4 mvp = uProjection * uView * uModel;
    gl_Position = mvp * vec4(aPosition, 1.0);
    vWorldPos = (uModel * vec4(aPosition, 1.0)).xyz;
    vWorldNormal = transpose(inverse(mat3(uModel))) * aNormal;
}
