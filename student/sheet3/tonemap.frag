#version 330 core
// Sheet 3, task "tonemap": fragment shader.
// The scene's linear light to display values. As handed out, it writes
// black.

in vec2 vUv;

uniform sampler2D uHdrImage;  // linear RGB, half float, nearest
uniform float uExposure;      // a linear factor

layout(location = 0) out vec4 fragColor;

void main() {
    // TODO 1: x = texture(uHdrImage, vUv).rgb * uExposure.
    // TODO 2: the ACES curve of Narkowicz, per channel:
    //         clamp(x (2.51 x + 0.03) / (x (2.43 x + 0.59) + 0.14), 0, 1).
    // TODO 3: write the sRGB encode of the result (README.md).
    fragColor = vec4(0.0, 0.0, 0.0, 1.0);
}
