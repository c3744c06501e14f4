#version 330 core
// Sheet 3, task "shadowmap" -- correct alternative "interface-block".
// The varyings in an interface block; the nine samples in one loop over an
// index 0..8, and the inside test as a box check on the point.
in Surface {
    vec3 world;
    vec3 normal;
    vec4 lightClip;
} fs;

uniform vec3 uLightPos;
uniform vec3 uLightColor;
uniform vec3 uAmbient;
uniform vec3 uAlbedo;
uniform sampler2D uShadowMap;

layout(location = 0) out vec4 fragColor;

float lit_share(float NdotL) {
    vec3 ndc = fs.lightClip.xyz / fs.lightClip.w;
    vec3 p = 0.5 * ndc + vec3(0.5);
    if (clamp(p.xy, 0.0, 1.0) != p.xy || p.z > 1.0) return 1.0;
    float bias = min(max(0.003 * tan(acos(NdotL)), 0.002), 0.02);
    vec2 texel = vec2(1.0) / vec2(textureSize(uShadowMap, 0));
    float depth = p.z - bias;
    float blocked = 0.0;
    for (int i = 0; i < 9; ++i) {
        vec2 offset = vec2(float(i % 3 - 1), float(i / 3 - 1));
        blocked += depth > texture(uShadowMap, p.xy + offset * texel).r ? 1.0 : 0.0;
    }
    return 1.0 - blocked / 9.0;
}

void main() {
    vec3 N = normalize(fs.normal);
    vec3 L = normalize(uLightPos - fs.world);
    float NdotL = max(dot(N, L), 0.0);
    vec3 color = uAmbient * uAlbedo + uLightColor * uAlbedo * NdotL * lit_share(NdotL);
    fragColor = vec4(color, 1.0);
}
