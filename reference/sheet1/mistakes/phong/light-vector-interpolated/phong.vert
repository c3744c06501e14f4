#version 330 core
// Sheet 1, task "phong" -- KNOWN MISTAKE "light-vector-interpolated": light direction computed per vertex and interpolated.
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
uniform vec3 uLightPos;      // world space

out vec3 vWorldPos;     // surface point, world space
out vec3 vWorldNormal;  // normal, world space (not unit length after interpolation)
out vec3 vLightDir;     // MISTAKE: the direction to the light, per vertex

void main() {
    vec4 worldPos = uModel * vec4(aPosition, 1.0);
    vWorldPos = worldPos.xyz;
    vLightDir = normalize(uLightPos - worldPos.xyz);  // MISTAKE: interpolated across the triangle
    vWorldNormal = uNormalMatrix * aNormal;  // normalised per fragment
    gl_Position = uProjection * uView * worldPos;
}
