#version 330 core
// Alternative: hands the eye-space position and normal to the fragment shader (mat3(uView) * world normal: the view is rigid).

layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;

uniform mat4 uModel;
uniform mat4 uView;
uniform mat4 uProjection;
uniform mat3 uNormalMatrix;

out vec3 vEyePos;
out vec3 vEyeNormal;

void main() {
    vec4 eyePos = uView * uModel * vec4(aPosition, 1.0);
    vEyePos = eyePos.xyz;
    vEyeNormal = mat3(uView) * (uNormalMatrix * aNormal);
    gl_Position = uProjection * eyePos;
}
