#version 330 core
// Sheet 3, task "tonemap" -- known mistake "not-encoded": the curve's linear output is written as it is, without the sRGB encode.
in vec2 vUv;

uniform sampler2D uHdrImage;
uniform float uExposure;

layout(location = 0) out vec4 fragColor;

// Narkowicz's fit of the ACES filmic curve, per channel.
vec3 aces(vec3 x) {
    return clamp(x * (2.51 * x + 0.03) / (x * (2.43 * x + 0.59) + 0.14), 0.0, 1.0);
}

void main() {
    vec3 hdr = texture(uHdrImage, vUv).rgb;
    vec3 mapped = aces(hdr * uExposure);
    // Linear values written straight to the display.
    fragColor = vec4(mapped, 1.0);
}
