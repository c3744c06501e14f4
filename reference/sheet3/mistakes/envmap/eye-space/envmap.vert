#version 330 core
// Sheet 3, task "envmap" -- known mistake "eye-space": the position and normal passed on in eye space.
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;

uniform mat4 uModel;
uniform mat4 uView;
uniform mat4 uViewProjection;
uniform mat3 uNormalMatrix;

out vec3 vEye;
out vec3 vEyeNormal;

void main() {
    vec4 world = uModel * vec4(aPosition, 1.0);
    vEye = (uView * world).xyz;
    // The view is a rotation and a translation, so its upper 3x3 turns the
    // world normal into eye space.
    vEyeNormal = mat3(uView) * (uNormalMatrix * aNormal);
    gl_Position = uViewProjection * world;
}
