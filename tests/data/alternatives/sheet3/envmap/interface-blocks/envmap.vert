#version 330 core
// Sheet 3, task "envmap" -- correct alternative "interface-blocks".
// The varyings in one named interface block.
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;

uniform mat4 uModel;
uniform mat4 uViewProjection;
uniform mat3 uNormalMatrix;

out Surface {
    vec3 position;  // world space
    vec3 normal;    // world space, not yet unit length
} surface;

void main() {
    vec4 world = uModel * vec4(aPosition, 1.0);
    surface.position = world.xyz;
    surface.normal = uNormalMatrix * aNormal;
    gl_Position = uViewProjection * world;
}
