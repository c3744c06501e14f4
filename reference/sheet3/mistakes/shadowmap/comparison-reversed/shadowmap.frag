#version 330 core
// Sheet 3, task "shadowmap" -- known mistake "comparison-reversed": the depth comparison is the wrong way round: lit where the point lies behind the stored depth.
in vec3 vWorld;
in vec3 vNormal;
in vec4 vLightClip;

uniform vec3 uLightPos;
uniform vec3 uLightColor;
uniform vec3 uAmbient;
uniform vec3 uAlbedo;
uniform sampler2D uShadowMap;

layout(location = 0) out vec4 fragColor;

// The share of the light that reaches this point: 3x3 percentage-closer
// filtering of depth comparisons, with a slope-scaled bias.
float lit_share(float NdotL) {
    vec3 p = vLightClip.xyz / vLightClip.w * 0.5 + 0.5;
    if (p.x < 0.0 || p.x > 1.0 || p.y < 0.0 || p.y > 1.0 || p.z > 1.0) return 1.0;
    float bias = clamp(0.003 * tan(acos(NdotL)), 0.002, 0.02);
    vec2 texel = 1.0 / vec2(textureSize(uShadowMap, 0));
    float lit = 0.0;
    for (int y = -1; y <= 1; ++y) {
        for (int x = -1; x <= 1; ++x) {
            float nearest = texture(uShadowMap, p.xy + vec2(x, y) * texel).r;
            lit += p.z - bias > nearest ? 1.0 : 0.0;
        }
    }
    return lit / 9.0;
}

void main() {
    vec3 N = normalize(vNormal);
    vec3 L = normalize(uLightPos - vWorld);
    float NdotL = max(dot(N, L), 0.0);
    vec3 color = uAmbient * uAlbedo + uLightColor * uAlbedo * NdotL * lit_share(NdotL);
    fragColor = vec4(color, 1.0);
}
