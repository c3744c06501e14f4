#version 330 core
// Sheet 3, task "tonemap" -- correct alternative "texel-fetch": the image read with texelFetch at gl_FragCoord, since the pass is the image's size.

uniform sampler2D uHdrImage;
uniform float uExposure;

layout(location = 0) out vec4 fragColor;

vec3 aces(vec3 x) {
    return clamp(x * (2.51 * x + 0.03) / (x * (2.43 * x + 0.59) + 0.14), 0.0, 1.0);
}

vec3 srgb_encode(vec3 c) {
    vec3 low = 12.92 * c;
    vec3 high = 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055;
    return mix(high, low, lessThanEqual(c, vec3(0.0031308)));
}

void main() {
    // The hdr target has the render's size, so the pixel's own texel is the
    // one nearest filtering at vUv would pick.
    vec3 hdr = texelFetch(uHdrImage, ivec2(gl_FragCoord.xy), 0).rgb;
    fragColor = vec4(srgb_encode(aces(hdr * uExposure)), 1.0);
}
