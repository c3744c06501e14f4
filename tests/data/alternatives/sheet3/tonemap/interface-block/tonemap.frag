#version 330 core
// Sheet 3, task "tonemap" -- correct alternative "interface-block": an interface block between the stages, the exposure read in the vertex shader, the encode as a loop over the channels.

in TonemapData {
    vec2 uv;
    flat float exposure;
} vIn;

uniform sampler2D uHdrImage;

layout(location = 0) out vec4 fragColor;

vec3 aces(vec3 x) {
    return clamp(x * (2.51 * x + 0.03) / (x * (2.43 * x + 0.59) + 0.14), 0.0, 1.0);
}

void main() {
    vec3 c = aces(texture(uHdrImage, vIn.uv).rgb * vIn.exposure);
    vec3 outc;
    for (int i = 0; i < 3; ++i) {
        outc[i] = c[i] <= 0.0031308 ? 12.92 * c[i] : 1.055 * pow(c[i], 1.0 / 2.4) - 0.055;
    }
    fragColor = vec4(outc, 1.0);
}
