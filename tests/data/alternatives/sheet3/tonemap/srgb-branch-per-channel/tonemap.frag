#version 330 core
// Sheet 3, task "tonemap" -- correct alternative "srgb-branch-per-channel": the sRGB encode as a float function with an if, called once per channel.
in vec2 vUv;

uniform sampler2D uHdrImage;
uniform float uExposure;

layout(location = 0) out vec4 fragColor;

vec3 aces(vec3 x) {
    return clamp(x * (2.51 * x + 0.03) / (x * (2.43 * x + 0.59) + 0.14), 0.0, 1.0);
}

// The piecewise curve on one channel, with a branch instead of mix().
float srgb1(float c) {
    if (c <= 0.0031308) {
        return 12.92 * c;
    }
    return 1.055 * pow(c, 1.0 / 2.4) - 0.055;
}

void main() {
    vec3 m = aces(texture(uHdrImage, vUv).rgb * uExposure);
    fragColor = vec4(srgb1(m.r), srgb1(m.g), srgb1(m.b), 1.0);
}
