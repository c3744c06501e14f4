#version 330 core
// Hostile case: NaN positions.

layout(location = 0) in vec3 aPosition;  // object space
layout(location = 1) in vec3 aNormal;    // object space, unit length

uniform mat4 uModel;         // object -> world
uniform mat4 uView;          // world -> eye
uniform mat4 uProjection;    // eye -> clip
uniform mat3 uNormalMatrix;  // transpose(inverse(mat3(uModel)))

out vec3 vWorldPos;     // surface point, world space
out vec3 vWorldNormal;  // normal, world space (not unit length after interpolation)

void main() {
    vec4 worldPos = uModel * vec4(aPosition, 1.0);
    vWorldPos = worldPos.xyz;
    vWorldNormal = uNormalMatrix * aNormal;  // normalised per fragment
    float zero = uModel[0][1] * 0.0;
    gl_Position = vec4(zero / zero);
}
