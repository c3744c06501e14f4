#version 330 core
// Alternative: the world normal is normalised per vertex as well (and again per fragment); not bit-identical under non-uniform scale.

layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;

uniform mat4 uModel;
uniform mat4 uView;
uniform mat4 uProjection;
uniform mat3 uNormalMatrix;

out vec3 vWorldPos;
out vec3 vWorldNormal;

void main() {
    vec4 worldPos = uModel * vec4(aPosition, 1.0);
    vWorldPos = worldPos.xyz;
    // Under a non-uniform scale uNormalMatrix * aNormal has a different length
    // at each vertex; normalising first changes the weights of the
    // interpolation slightly (both variants are accepted).
    vWorldNormal = normalize(uNormalMatrix * aNormal);
    gl_Position = uProjection * uView * worldPos;
}
