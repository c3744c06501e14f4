#version 330 core
// Sheet 3, task "microfacet" -- correct alternative "interface-block".
// The world-space position and normal passed in an interface block, the
// clip position through uModel and the view and projection apart.
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;

uniform mat4 uModel;
uniform mat4 uView;
uniform mat4 uProjection;
uniform mat3 uNormalMatrix;

out Surface {
    vec3 position;   // world space
    vec3 normal;     // world space, not normalised
} vs_out;

void main() {
    vec4 world = uModel * vec4(aPosition, 1.0);
    vs_out.position = world.xyz;
    vs_out.normal = uNormalMatrix * aNormal;
    gl_Position = uProjection * (uView * world);
}
