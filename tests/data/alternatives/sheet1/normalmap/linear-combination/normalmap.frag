#version 330 core
// Alternative: TBN * n written out as n.x T + n.y B + n.z Ng, the texel decode in a helper, s as 1 / sqrt(max(T.T, B.B)).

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

// [0, 1] texel -> [-1, 1] tangent-space normal.
vec3 decodeNormal(vec3 texel) {
    return texel * 2.0 - vec3(1.0);
}

void main() {
    vec3 P = vWorldPos;
    vec3 Ng = normalize(vWorldNormal);
    vec2 uv = vTexCoord;

    vec3 dpdx = dFdx(P);
    vec3 dpdy = dFdy(P);
    vec2 duvdx = dFdx(uv);
    vec2 duvdy = dFdy(uv);

    // Gradients of u and v in the tangent plane, times the (dropped) determinant.
    vec3 T = duvdx.s * cross(dpdy, Ng) - duvdy.s * cross(dpdx, Ng);
    vec3 B = duvdx.t * cross(dpdy, Ng) - duvdy.t * cross(dpdx, Ng);
    float s = 1.0 / sqrt(max(dot(T, T), dot(B, B)));

    vec3 n = decodeNormal(texture(uNormalMap, uv).rgb);
    vec3 N = normalize(n.x * s * T + n.y * s * B + n.z * Ng);

    vec3 L = normalize(uLightPos - P);
    vec3 V = normalize(uCameraPos - P);
    vec3 R = reflect(-L, N);

    float NdotL = dot(N, L);
    vec3 diffuse = uKd * max(NdotL, 0.0);
    vec3 specular = NdotL > 0.0 ? uKs * pow(max(dot(R, V), 0.0), uShininess) : vec3(0.0);

    fragColor = vec4(uAmbient * uKd + uLightColor * (diffuse + specular), 1.0);
}
