#version 330 core
// Sheet 3, task "tonemap": vertex shader of the full-screen triangle. It is
// complete as handed out: the positions are in clip space already.

layout(location = 0) in vec3 aPosition;  // clip space
layout(location = 2) in vec2 aTexCoord;  // 0 to 1 over the image

out vec2 vUv;

void main() {
    vUv = aTexCoord;
    gl_Position = vec4(aPosition, 1.0);
}
