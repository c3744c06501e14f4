#version 330 core
// Sheet 3, task "shadowmap" -- correct alternative "fragment-light-space".
// Only the world-space position and normal go to the fragment shader; the
// light's clip space is taken there, from the interpolated world position.
// The transform is affine in the world position, so interpolating the world
// position and transforming it gives the same point as transforming the
// vertices and interpolating.
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;

uniform mat4 uModel;
uniform mat4 uViewProjection;
uniform mat3 uNormalMatrix;

out vec3 vWorld;
out vec3 vNormal;

void main() {
    vec4 world = uModel * vec4(aPosition, 1.0);
    vWorld = world.xyz;
    vNormal = uNormalMatrix * aNormal;
    gl_Position = uViewProjection * world;
}
