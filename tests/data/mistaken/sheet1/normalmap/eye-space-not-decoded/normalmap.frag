#version 330 core
// Student-style submission with one misconception: the cotangent frame in
// eye space, with the normal-map texel used as the tangent-space normal as
// it is, without mapping [0, 1] to [-1, 1].

in vec3 vEyePos;
in vec3 vEyeNormal;
in vec2 vTexCoord;

uniform mat4 uView;
uniform vec3 uLightPos;
uniform vec3 uLightColor;
uniform vec3 uAmbient;
uniform vec3 uKd;
uniform vec3 uKs;
uniform float uShininess;
uniform sampler2D uNormalMap;

layout(location = 0) out vec4 fragColor;

void main() {
    vec3 Ng = normalize(vEyeNormal);
    vec3 q0 = dFdx(vEyePos);
    vec3 q1 = dFdy(vEyePos);
    vec2 st0 = dFdx(vTexCoord);
    vec2 st1 = dFdy(vTexCoord);
    vec3 q1perp = cross(q1, Ng);
    vec3 q0perp = cross(Ng, q0);
    vec3 T = q1perp * st0.s + q0perp * st1.s;
    vec3 B = q1perp * st0.t + q0perp * st1.t;
    float invmax = inversesqrt(max(dot(T, T), dot(B, B)));
    mat3 TBN = mat3(T * invmax, B * invmax, Ng);

    vec3 mapN = texture(uNormalMap, vTexCoord).rgb;  // MISTAKE: not decoded
    vec3 N = normalize(TBN * mapN);

    vec3 L = normalize((uView * vec4(uLightPos, 1.0)).xyz - vEyePos);
    vec3 V = normalize(-vEyePos);
    float NdotL = dot(N, L);
    vec3 color = uAmbient * uKd + uLightColor * uKd * max(NdotL, 0.0);
    if (NdotL > 0.0) {
        color += uLightColor * uKs * pow(max(dot(reflect(-L, N), V), 0.0), uShininess);
    }
    fragColor = vec4(color, 1.0);
}
