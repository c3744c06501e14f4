#version 330 core
// Sheet 3, task "tonemap" -- known mistake "per-luminance": the curve is applied to the luminance and the colour scaled by aces(L) / L, not per channel.
in vec2 vUv;

uniform sampler2D uHdrImage;
uniform float uExposure;

layout(location = 0) out vec4 fragColor;

// Narkowicz's fit of the ACES filmic curve, on one value.
float aces(float x) {
    return clamp(x * (2.51 * x + 0.03) / (x * (2.43 * x + 0.59) + 0.14), 0.0, 1.0);
}

vec3 srgb_encode(vec3 c) {
    vec3 low = 12.92 * c;
    vec3 high = 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055;
    return mix(high, low, lessThanEqual(c, vec3(0.0031308)));
}

void main() {
    vec3 x = texture(uHdrImage, vUv).rgb * uExposure;
    // The curve on the luminance only; the colour keeps its ratios.
    float L = dot(x, vec3(0.2126, 0.7152, 0.0722));
    vec3 mapped = L > 0.0 ? x * (aces(L) / L) : vec3(0.0);
    fragColor = vec4(srgb_encode(mapped), 1.0);
}
