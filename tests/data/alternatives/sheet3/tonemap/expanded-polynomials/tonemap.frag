#version 330 core
// Sheet 3, task "tonemap" -- correct alternative "expanded-polynomials": the curve as a ratio of expanded polynomials, (2.51 x^2 + 0.03 x) / (2.43 x^2 + 0.59 x + 0.14).
in vec2 vUv;

uniform sampler2D uHdrImage;
uniform float uExposure;

layout(location = 0) out vec4 fragColor;

// The same rational function with its polynomials multiplied out.
vec3 aces(vec3 x) {
    vec3 x2 = x * x;
    vec3 num = 2.51 * x2 + 0.03 * x;
    vec3 den = 2.43 * x2 + 0.59 * x + 0.14;
    return clamp(num / den, 0.0, 1.0);
}

vec3 srgb_encode(vec3 c) {
    vec3 low = 12.92 * c;
    vec3 high = 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055;
    return mix(high, low, lessThanEqual(c, vec3(0.0031308)));
}

void main() {
    vec3 x = uExposure * texture(uHdrImage, vUv).rgb;
    fragColor = vec4(srgb_encode(aces(x)), 1.0);
}
