#version 330 core
// Sheet 3, task "envmap" -- known mistake "object-space-normal": the normal passed on in object space.
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;

uniform mat4 uModel;
uniform mat4 uViewProjection;

out vec3 vWorld;
out vec3 vNormal;

void main() {
    vec4 world = uModel * vec4(aPosition, 1.0);
    vWorld = world.xyz;
    // The mesh's normal as it is: it does not turn with the object, so a
    // rotated model reflects as if it were not rotated.
    vNormal = aNormal;
    gl_Position = uViewProjection * world;
}
