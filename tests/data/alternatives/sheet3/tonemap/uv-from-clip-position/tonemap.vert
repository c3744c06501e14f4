#version 330 core
// Sheet 3, task "tonemap" -- correct alternative "uv-from-position": the uv derived from the clip-space position.
layout(location = 0) in vec3 aPosition;  // clip space

out vec2 vUv;

void main() {
    // Clip space -1..1 maps to 0..1 over the image; the triangle's corners
    // outside the screen extrapolate it exactly as aTexCoord does.
    vUv = aPosition.xy * 0.5 + 0.5;
    gl_Position = vec4(aPosition, 1.0);
}
