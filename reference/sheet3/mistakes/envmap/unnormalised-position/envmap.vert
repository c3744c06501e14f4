#version 330 core
// Sheet 3, task "envmap" -- known mistake "unnormalised-position": the incident direction normalised per vertex.
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;

uniform mat4 uModel;
uniform mat4 uViewProjection;
uniform mat3 uNormalMatrix;
uniform vec3 uCameraPos;

out vec3 vIncident;
out vec3 vNormal;

void main() {
    vec4 world = uModel * vec4(aPosition, 1.0);
    // A unit vector at each vertex; between the vertices the rasteriser
    // blends them, and a blend of unit vectors is shorter than 1.
    vIncident = normalize(world.xyz - uCameraPos);
    vNormal = uNormalMatrix * aNormal;
    gl_Position = uViewProjection * world;
}
