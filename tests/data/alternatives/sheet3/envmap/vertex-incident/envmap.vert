#version 330 core
// Sheet 3, task "envmap" -- correct alternative "vertex-incident".
// The incident vector P - uCameraPos per vertex, not normalised: it is an
// affine function of the world position, so its perspective-correct
// interpolation is exactly P - uCameraPos at each fragment.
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
    vIncident = world.xyz - uCameraPos;
    vNormal = uNormalMatrix * aNormal;
    gl_Position = uViewProjection * world;
}
