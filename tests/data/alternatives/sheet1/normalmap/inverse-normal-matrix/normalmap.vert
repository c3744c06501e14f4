#version 330 core
// Alternative: normals with transpose(inverse(mat3(uModel))) computed in the shader; gl_Position as uProjection * (uView * (uModel * p)).

layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in vec2 aTexCoord;

uniform mat4 uModel;
uniform mat4 uView;
uniform mat4 uProjection;

out vec3 vWorldPos;
out vec3 vWorldNormal;
out vec2 vTexCoord;

void main() {
    vec4 p = vec4(aPosition, 1.0);
    vWorldPos = vec3(uModel * p);
    vWorldNormal = transpose(inverse(mat3(uModel))) * aNormal;
    vTexCoord = aTexCoord;
    gl_Position = uProjection * (uView * (uModel * p));
}
