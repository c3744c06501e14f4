#version 330 core
// Sheet 3, task "tonemap" -- known mistake "reinhard": Reinhard's curve x / (1 + x) is used instead of Narkowicz's ACES fit.
in vec2 vUv;

uniform sampler2D uHdrImage;
uniform float uExposure;

layout(location = 0) out vec4 fragColor;

// Reinhard's operator instead of the ACES fit.
vec3 tonecurve(vec3 x) {
    return x / (1.0 + x);
}

vec3 srgb_encode(vec3 c) {
    vec3 low = 12.92 * c;
    vec3 high = 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055;
    return mix(high, low, lessThanEqual(c, vec3(0.0031308)));
}

void main() {
    vec3 hdr = texture(uHdrImage, vUv).rgb;
    vec3 mapped = tonecurve(hdr * uExposure);
    fragColor = vec4(srgb_encode(mapped), 1.0);
}
