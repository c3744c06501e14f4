#version 330 core
// Sheet 3, task "tonemap" -- correct alternative "interface-block": the uv and the exposure in an output block.
layout(location = 0) in vec3 aPosition;  // clip space
layout(location = 2) in vec2 aTexCoord;  // 0 to 1 over the image

uniform float uExposure;

// The exposure is the same at every vertex, so interpolating it changes nothing.
out TonemapData {
    vec2 uv;
    flat float exposure;
} vOut;

void main() {
    vOut.uv = aTexCoord;
    vOut.exposure = uExposure;
    gl_Position = vec4(aPosition, 1.0);
}
