#version 330 core
// Sheet 3, task "shadowmap" -- correct alternative "interface-block".
// The varyings in one interface block between the stages.
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;

uniform mat4 uModel;
uniform mat4 uViewProjection;
uniform mat3 uNormalMatrix;
uniform mat4 uLightViewProjection;

out Surface {
    vec3 world;
    vec3 normal;
    vec4 lightClip;
} vs;

void main() {
    vec4 world = uModel * vec4(aPosition, 1.0);
    vs.world = world.xyz;
    vs.normal = uNormalMatrix * aNormal;
    vs.lightClip = uLightViewProjection * world;
    gl_Position = uViewProjection * world;
}
