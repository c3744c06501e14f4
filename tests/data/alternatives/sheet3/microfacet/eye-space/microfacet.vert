#version 330 core
// Sheet 3, task "microfacet" -- correct alternative "eye-space".
// Position and normal in eye space. The view matrix is a rotation and a
// translation, so mat3(uView) carries the world normal into eye space
// without an inverse transpose, and lengths and angles stay as they were.
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;

uniform mat4 uModel;
uniform mat4 uView;
uniform mat4 uProjection;
uniform mat3 uNormalMatrix;

out vec3 vEyePos;
out vec3 vEyeNormal;

void main() {
    vec4 eye = uView * uModel * vec4(aPosition, 1.0);
    vEyePos = eye.xyz;
    vEyeNormal = mat3(uView) * (uNormalMatrix * aNormal);
    gl_Position = uProjection * eye;
}
