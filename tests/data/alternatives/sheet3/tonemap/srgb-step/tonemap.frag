#version 330 core
// Sheet 3, task "tonemap" -- correct alternative "srgb-step": the sRGB encode's two pieces selected with step(), the power as exp2(log2(c) / 2.4).
in vec2 vUv;

uniform sampler2D uHdrImage;
uniform float uExposure;

layout(location = 0) out vec4 fragColor;

vec3 aces(vec3 x) {
    return clamp(x * (2.51 * x + 0.03) / (x * (2.43 * x + 0.59) + 0.14), 0.0, 1.0);
}

void main() {
    vec3 c = aces(texture(uHdrImage, vUv).rgb * uExposure);
    // step(c, t) is 1 where t >= c, so 1 - step(c, t) is 1 exactly where
    // c > t: the power piece, with c == t on the linear piece as the
    // contract's "<=" says. log2(0) is -inf and exp2 of it 0: harmless, the
    // linear piece is taken there.
    vec3 high = 1.055 * exp2(log2(c) * (1.0 / 2.4)) - 0.055;
    vec3 sel = 1.0 - step(c, vec3(0.0031308));
    fragColor = vec4(mix(12.92 * c, high, sel), 1.0);
}
