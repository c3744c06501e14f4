#version 330 core
// Alternative: R written out as 2 (N.L) N - L, clamp() for N.L, the specular term gated with an if.

in vec3 vWorldPos;
in vec3 vWorldNormal;
in vec2 vTexCoord;

uniform vec3 uCameraPos;
uniform vec3 uLightPos;
uniform vec3 uLightColor;
uniform vec3 uAmbient;
uniform vec3 uKd;
uniform vec3 uKs;
uniform float uShininess;
uniform sampler2D uNormalMap;

layout(location = 0) out vec4 fragColor;

mat3 cotangentFrame(vec3 Ng, vec3 p, vec2 uv) {
    vec3 dp1 = dFdx(p);
    vec3 dp2 = dFdy(p);
    vec2 duv1 = dFdx(uv);
    vec2 duv2 = dFdy(uv);

    vec3 dp2perp = cross(dp2, Ng);
    vec3 dp1perp = cross(Ng, dp1);
    vec3 T = dp2perp * duv1.x + dp1perp * duv2.x;
    vec3 B = dp2perp * duv1.y + dp1perp * duv2.y;

    float s = inversesqrt(max(dot(T, T), dot(B, B)));
    return mat3(T * s, B * s, Ng);
}

void main() {
    vec3 Ng = normalize(vWorldNormal);
    vec3 nTex = 2.0 * texture(uNormalMap, vTexCoord).rgb - 1.0;
    vec3 N = normalize(cotangentFrame(Ng, vWorldPos, vTexCoord) * nTex);

    vec3 L = normalize(uLightPos - vWorldPos);
    vec3 V = normalize(uCameraPos - vWorldPos);

    float NdotL = dot(N, L);
    vec3 color = uAmbient * uKd + uLightColor * uKd * clamp(NdotL, 0.0, 1.0);
    if (NdotL > 0.0) {
        vec3 R = 2.0 * NdotL * N - L;
        color += uLightColor * uKs * pow(max(dot(R, V), 0.0), uShininess);
    }
    fragColor = vec4(color, 1.0);
}
