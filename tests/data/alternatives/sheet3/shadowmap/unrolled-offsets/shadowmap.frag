#version 330 core
// Sheet 3, task "shadowmap" -- correct alternative "unrolled-offsets".
// The nine samples written out with textureOffset, whose constant texel
// offsets are the contract's vec2(x, y) * texel; and the slope of the bias,
// tan(acos(x)), as sqrt(1 - x^2) / x.
in vec3 vWorld;
in vec3 vNormal;
in vec4 vLightClip;

uniform vec3 uLightPos;
uniform vec3 uLightColor;
uniform vec3 uAmbient;
uniform vec3 uAlbedo;
uniform sampler2D uShadowMap;

layout(location = 0) out vec4 fragColor;

// 1 where the depth d is no farther from the light than the texel at the
// constant offset o (in texels) from p.xy. textureOffset needs the offset as
// a constant expression, so the nine reads are written out in place.
#define LIT(o) (d <= textureOffset(uShadowMap, p.xy, o).r ? 1.0 : 0.0)

void main() {
    vec3 N = normalize(vNormal);
    vec3 L = normalize(uLightPos - vWorld);
    float NdotL = max(dot(N, L), 0.0);

    vec3 p = vLightClip.xyz / vLightClip.w * 0.5 + 0.5;
    float lit = 1.0;
    bool inside = all(greaterThanEqual(p.xy, vec2(0.0))) && all(lessThanEqual(p.xy, vec2(1.0))) && p.z <= 1.0;
    if (inside) {
        // tan(acos(x)) = sin / cos; a grazing x below 0.148 gives a slope
        // over 0.02 / 0.003 anyway, so keeping x above 1e-6 changes nothing.
        float slope = sqrt(max(1.0 - NdotL * NdotL, 0.0)) / max(NdotL, 1e-6);
        float d = p.z - clamp(0.003 * slope, 0.002, 0.02);
        float sum = LIT(ivec2(-1, -1)) + LIT(ivec2(0, -1)) + LIT(ivec2(1, -1))
                  + LIT(ivec2(-1,  0)) + LIT(ivec2(0,  0)) + LIT(ivec2(1,  0))
                  + LIT(ivec2(-1,  1)) + LIT(ivec2(0,  1)) + LIT(ivec2(1,  1));
        lit = sum / 9.0;
    }
    vec3 color = uAlbedo * uAmbient + uAlbedo * uLightColor * (NdotL * lit);
    fragColor = vec4(color, 1.0);
}
