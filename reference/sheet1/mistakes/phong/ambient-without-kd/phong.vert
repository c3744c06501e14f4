#version 330 core
// Sheet 1, task "phong" -- KNOWN MISTAKE "ambient-without-kd": ambient light not multiplied by the diffuse colour.
// Not a solution: the reference with one deliberate misconception, rendered
// to recognise it in student submissions. Derived from the "phong" model solution, vertex shader.
// Phong shading: the vertex shader only transforms; it hands the world-space
// position and normal to the fragment shader, which does the lighting.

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
    gl_Position = uProjection * uView * worldPos;
}
