#version 330 core
// Sheet 3, task "microfacet" -- correct alternative "visibility-form".
// The Smith-Schlick term and the denominator in one expression:
//   G / (4 (N.L)(N.V)) = 1 / (4 (N.L (1 - k) + k)(N.V (1 - k) + k)),
// the "visibility" form. Where 4 (N.L)(N.V) drops below 0.0001 the contract
// clamps the denominator; that only happens where N.L or N.V is nearly 0,
// and there the final N.L (or G itself) makes both forms vanish, so the
// cancelled form is kept wherever the clamp does not bite and the clamped one
// is used where it does.
in vec3 vWorld;
in vec3 vNormal;

uniform vec3 uCameraPos;
uniform vec3 uLightPos;
uniform vec3 uLightColor;
uniform vec3 uAmbient;
uniform vec3 uBaseColor;
uniform float uMetallic;
uniform float uRoughness;

layout(location = 0) out vec4 fragColor;

const float PI = 3.14159265358979;

vec3 srgb_encode(vec3 c) {
    c = clamp(c, 0.0, 1.0);
    vec3 low = 12.92 * c;
    vec3 high = 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055;
    return mix(high, low, lessThanEqual(c, vec3(0.0031308)));
}

void main() {
    vec3 N = normalize(vNormal);
    vec3 V = normalize(uCameraPos - vWorld);
    vec3 L = normalize(uLightPos - vWorld);
    vec3 H = normalize(L + V);
    float NdotL = max(dot(N, L), 0.0);
    float NdotV = max(dot(N, V), 0.0);
    float NdotH = max(dot(N, H), 0.0);
    float VdotH = max(dot(V, H), 0.0);

    float alpha = uRoughness * uRoughness;
    float a2 = alpha * alpha;
    float t = NdotH * NdotH * (a2 - 1.0) + 1.0;
    float D = a2 / (PI * t * t);

    float k = alpha / 2.0;
    float gl = NdotL * (1.0 - k) + k;   // G1(N.L) = N.L / gl
    float gv = NdotV * (1.0 - k) + k;   // G1(N.V) = N.V / gv
    float denom = 4.0 * NdotL * NdotV;
    // Both branches are the contract's G / max(4 (N.L)(N.V), 0.0001).
    float vis = denom >= 1e-4 ? 1.0 / (4.0 * gl * gv)
                              : (NdotL * NdotV) / (gl * gv * 1e-4);

    vec3 F0 = mix(vec3(0.04), uBaseColor, uMetallic);
    vec3 F = F0 + (1.0 - F0) * pow(1.0 - VdotH, 5.0);

    vec3 specular = D * vis * F;
    vec3 kd = (1.0 - F) * (1.0 - uMetallic);
    vec3 color = uAmbient * uBaseColor
               + (kd * uBaseColor / PI + specular) * uLightColor * NdotL;
    fragColor = vec4(srgb_encode(color), 1.0);
}
