#version 330 core
// Sheet 3, task "microfacet" -- correct alternative "d-factored".
// GGX written as the square of one ratio: with c = N.H,
//   (c^2 (a^2 - 1) + 1) = c^2 a^2 + (1 - c^2),
//   D = (a / (c^2 a^2 + (1 - c^2)))^2 / pi,
// the same number, the sine squared of the half-vector's angle kept apart.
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
const float INV_PI = 0.318309886183791;

float ggx(float c, float a) {
    float c2 = c * c;
    float q = a / (c2 * a * a + (1.0 - c2));
    return q * q * INV_PI;
}

float g1(float x, float k) {
    return x / mix(k, 1.0, x);   // x (1 - k) + k written as a mix
}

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
    float D = ggx(NdotH, alpha);
    float k = 0.5 * alpha;
    float G = g1(NdotL, k) * g1(NdotV, k);
    vec3 F0 = uMetallic * uBaseColor + (1.0 - uMetallic) * vec3(0.04);
    vec3 F = mix(F0, vec3(1.0), pow(1.0 - VdotH, 5.0));

    vec3 specular = D * G * F / max(4.0 * NdotL * NdotV, 1e-4);
    vec3 diffuse = (vec3(1.0) - F) * (1.0 - uMetallic) * uBaseColor * INV_PI;
    vec3 color = uAmbient * uBaseColor + (diffuse + specular) * uLightColor * NdotL;
    fragColor = vec4(srgb_encode(color), 1.0);
}
