#version 330 core
// Sheet 3, task "shadowmap" -- correct alternative "texel-fetch".
// The nine depths read with texelFetch at integer texel coordinates. With
// nearest filtering, texture() at uv reads texel floor(uv * size), and the
// clamp-to-edge wrap keeps the index inside the map, so clamping the index
// by hand reads the same texels.
in vec3 vWorld;
in vec3 vNormal;
in vec4 vLightClip;

uniform vec3 uLightPos;
uniform vec3 uLightColor;
uniform vec3 uAmbient;
uniform vec3 uAlbedo;
uniform sampler2D uShadowMap;

layout(location = 0) out vec4 fragColor;

float lit_share(float NdotL) {
    vec3 p = vLightClip.xyz / vLightClip.w * 0.5 + 0.5;
    if (p.x < 0.0 || p.x > 1.0 || p.y < 0.0 || p.y > 1.0 || p.z > 1.0) return 1.0;
    float bias = clamp(0.003 * tan(acos(NdotL)), 0.002, 0.02);
    ivec2 size = textureSize(uShadowMap, 0);
    ivec2 centre = ivec2(floor(p.xy * vec2(size)));
    int lit = 0;
    for (int y = -1; y <= 1; ++y) {
        for (int x = -1; x <= 1; ++x) {
            ivec2 t = clamp(centre + ivec2(x, y), ivec2(0), size - 1);
            if (p.z - bias <= texelFetch(uShadowMap, t, 0).r) ++lit;
        }
    }
    return float(lit) / 9.0;
}

void main() {
    vec3 N = normalize(vNormal);
    vec3 L = normalize(uLightPos - vWorld);
    float NdotL = max(dot(N, L), 0.0);
    vec3 color = uAmbient * uAlbedo + uLightColor * uAlbedo * NdotL * lit_share(NdotL);
    fragColor = vec4(color, 1.0);
}
