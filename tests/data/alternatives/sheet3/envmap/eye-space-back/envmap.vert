#version 330 core
// Sheet 3, task "envmap" -- correct alternative "eye-space-back".
// Position and normal in eye space, where the eye is the origin.
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;

uniform mat4 uModel;
uniform mat4 uView;
uniform mat4 uProjection;
uniform mat3 uNormalMatrix;

out vec3 vEye;
out vec3 vEyeNormal;

void main() {
    vec4 eye = uView * (uModel * vec4(aPosition, 1.0));
    vEye = eye.xyz;
    // The view matrix is rigid, so its 3x3 part carries normals as well.
    vEyeNormal = mat3(uView) * (uNormalMatrix * aNormal);
    gl_Position = uProjection * eye;
}
