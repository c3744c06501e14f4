#version 330 core
// Sheet 3, task "tonemap" -- correct alternative "exposure-in-coefficients": the exposure folded into the curve's coefficients, the curve taken of the raw sample.
in vec2 vUv;

uniform sampler2D uHdrImage;
uniform float uExposure;

layout(location = 0) out vec4 fragColor;

vec3 srgb_encode(vec3 c) {
    vec3 low = 12.92 * c;
    vec3 high = 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055;
    return mix(high, low, lessThanEqual(c, vec3(0.0031308)));
}

void main() {
    vec3 h = texture(uHdrImage, vUv).rgb;
    float e = uExposure;
    // aces(e h) = e h (2.51 e h + 0.03) / (e h (2.43 e h + 0.59) + 0.14):
    // the powers of e go into the coefficients of h.
    float e2 = e * e;
    vec3 num = h * (2.51 * e2 * h + 0.03 * e);
    vec3 den = h * (2.43 * e2 * h + 0.59 * e) + 0.14;
    fragColor = vec4(srgb_encode(clamp(num / den, 0.0, 1.0)), 1.0);
}
