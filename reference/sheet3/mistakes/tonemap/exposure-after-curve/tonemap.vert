#version 330 core
// Sheet 3, task "tonemap": reference vertex shader (the full-screen triangle).
layout(location = 0) in vec3 aPosition;  // clip space
layout(location = 2) in vec2 aTexCoord;  // 0 to 1 over the image

out vec2 vUv;

void main() {
    vUv = aTexCoord;
    gl_Position = vec4(aPosition, 1.0);
}
