#version 330 core
// Sheet 3, task "shadowmap" -- correct alternative "fragment-light-space".
// The light's clip space from the world position per fragment, and each
// depth comparison as step(): step(edge, x) is 1 exactly where x >= edge,
// which is the contract's p.z - bias <= stored depth.
in vec3 vWorld;
in vec3 vNormal;

uniform vec3 uLightPos;
uniform vec3 uLightColor;
uniform vec3 uAmbient;
uniform vec3 uAlbedo;
uniform sampler2D uShadowMap;
uniform mat4 uLightViewProjection;

layout(location = 0) out vec4 fragColor;

float lit_share(vec3 world, float NdotL) {
    vec4 c = uLightViewProjection * vec4(world, 1.0);
    vec3 p = c.xyz / c.w * 0.5 + 0.5;
    // Outside the light's view nothing is known about occluders: lit.
    if (any(lessThan(p.xy, vec2(0.0))) || any(greaterThan(p.xy, vec2(1.0))) || p.z > 1.0) return 1.0;
    float bias = clamp(0.003 * tan(acos(NdotL)), 0.002, 0.02);
    vec2 texel = 1.0 / vec2(textureSize(uShadowMap, 0));
    float lit = 0.0;
    for (int y = -1; y <= 1; ++y)
        for (int x = -1; x <= 1; ++x)
            lit += step(p.z - bias, texture(uShadowMap, p.xy + vec2(x, y) * texel).r);
    return lit / 9.0;
}

void main() {
    vec3 N = normalize(vNormal);
    vec3 L = normalize(uLightPos - vWorld);
    float NdotL = max(dot(N, L), 0.0);
    vec3 color = uAlbedo * (uAmbient + uLightColor * NdotL * lit_share(vWorld, NdotL));
    fragColor = vec4(color, 1.0);
}
