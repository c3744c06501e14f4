#version 330 core
// Alternative: L and V normalised from interpolated vertex-shader vectors; (R.V)^n as exp2(log2(R.V) * n), gate via step().

in vec3 vWorldPos;
in vec3 vWorldNormal;
in vec3 vToLight;
in vec3 vToEye;
in vec2 vTexCoord;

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
    vec3 n = 2.0 * texture(uNormalMap, vTexCoord).rgb - 1.0;
    vec3 N = normalize(cotangentFrame(Ng, vWorldPos, vTexCoord) * n);

    vec3 L = normalize(vToLight);
    vec3 V = normalize(vToEye);
    vec3 R = reflect(-L, N);

    float NdotL = dot(N, L);
    // log2(0) = -inf: keep the base positive; 1e-30^n underflows to 0 anyway.
    float spec = exp2(log2(max(dot(R, V), 1e-30)) * uShininess) * (1.0 - step(NdotL, 0.0));

    vec3 color = uAmbient * uKd + uLightColor * (uKd * max(NdotL, 0.0) + uKs * spec);
    fragColor = vec4(color, 1.0);
}
