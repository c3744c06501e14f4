#version 330 core
// The environment pass: one full-screen triangle per cube face.
layout(location = 0) in vec3 aPosition;  // clip space
layout(location = 2) in vec2 aTexCoord;  // 0 to 1 over the face

out vec2 vFace;

void main() {
    vFace = aTexCoord * 2.0 - 1.0;
    gl_Position = vec4(aPosition, 1.0);
}
