#version 330 core
// Sheet 2, task "toksvig" -- correct alternative "variance-form".
// Toksvig's filtering of the specular exponent: the mip-mapped normal map
// averages the unit normals, and the shorter the average, the more the
// normals under the pixel spread, so the exponent s is lowered to
//   s' = s |N| / (|N| + s (1 - |N|)).
// The lobe is normalised Blinn-Phong, s'/(2 pi) (n·h)^s', the flat-surface
// limit of LEAN's Gaussian.

in vec3 vWorldPos;
in vec3 vWorldNormal;
in vec2 vTexCoord;

uniform vec3 uCameraPos;  // world space
uniform vec3 uLightPos;   // world space
uniform vec3 uLightColor;
uniform vec3 uAmbient;
uniform vec3 uKd;
uniform vec3 uKs;
uniform float uShininess;      // s
uniform sampler2D uNormalMap;  // unit 0: n * 0.5 + 0.5, 16 bits, mip-mapped unit normals

layout(location = 0) out vec4 fragColor;

const float PI = 3.14159265358979;

// Scale-invariant cotangent frame of Sheet 1: columns T, B (along increasing
// u, v) and Ng.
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
    vec3 P = vWorldPos;
    vec3 Ng = normalize(vWorldNormal);
    vec2 uv = vTexCoord;

    mat3 frame = cotangentFrame(Ng, P, uv);
    vec3 T = normalize(frame[0]);
    vec3 Bt = normalize(frame[1]);

    // The filtered normal, not renormalised: its length measures the spread.
    vec3 averaged = 2.0 * texture(uNormalMap, uv).rgb - 1.0;
    float len = min(length(averaged), 1.0);
    vec3 N = normalize(T * averaged.x + Bt * averaged.y + Ng * averaged.z);

    float s = uShininess;
    // The same exponent from the variance of the normals, (1 - a) / a,
    // added to the base variance 1 / s.
    float variance = (1.0 - len) / max(len, 1e-4);
    float sFiltered = 1.0 / (1.0 / s + variance);

    vec3 L = normalize(uLightPos - P);   // towards the light
    vec3 V = normalize(uCameraPos - P);  // towards the eye
    vec3 H = normalize(L + V);

    vec3 diffuse = uKd * max(dot(N, L), 0.0);
    vec3 specular = vec3(0.0);
    if (dot(L, Ng) > 0.0) {
        specular = uKs * (sFiltered / (2.0 * PI)) * pow(max(dot(N, H), 0.0), sFiltered);
    }

    vec3 color = uAmbient * uKd + uLightColor * (diffuse + specular);
    fragColor = vec4(color, 1.0);  // linear, not gamma-encoded
}
