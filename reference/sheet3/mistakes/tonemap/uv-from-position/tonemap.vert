#version 330 core
// Sheet 3, task "tonemap" -- known mistake "uv-from-position": the image coordinate is taken from the clip-space position, -1 to 1, without mapping it to 0 to 1.
layout(location = 0) in vec3 aPosition;  // clip space
layout(location = 2) in vec2 aTexCoord;  // 0 to 1 over the image

out vec2 vUv;

void main() {
    // The clip-space position used as the uv as it is: only the upper right
    // quarter of the screen reads inside the image.
    vUv = aPosition.xy;
    gl_Position = vec4(aPosition, 1.0);
}
