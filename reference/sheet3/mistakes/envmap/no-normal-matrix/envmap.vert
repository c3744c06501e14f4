#version 330 core
// Sheet 3, task "envmap" -- known mistake "no-normal-matrix": the normal turned by the model matrix itself.
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;

uniform mat4 uModel;
uniform mat4 uViewProjection;

out vec3 vWorld;
out vec3 vNormal;

void main() {
    vec4 world = uModel * vec4(aPosition, 1.0);
    vWorld = world.xyz;
    // Right for rotations and uniform scale only: a non-uniform scale
    // stretches normals the way it stretches the surface, where they must be
    // squeezed (transpose(inverse(mat3(uModel))) = uNormalMatrix).
    vNormal = mat3(uModel) * aNormal;
    gl_Position = uViewProjection * world;
}
