#version 330 core
// Sheet 3, task "microfacet" -- known mistake "no-n-dot-l": the light's contribution not multiplied by N.L at the end.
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

float distribution_ggx(float NdotH, float alpha) {
    float a2 = alpha * alpha;
    float d = NdotH * NdotH * (a2 - 1.0) + 1.0;
    return a2 / (PI * d * d);
}

float smith_schlick_g1(float NdotX, float k) {
    return NdotX / (NdotX * (1.0 - k) + k);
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
    float D = distribution_ggx(NdotH, alpha);
    float k = alpha / 2.0;
    float G = smith_schlick_g1(NdotL, k) * smith_schlick_g1(NdotV, k);
    vec3 F0 = mix(vec3(0.04), uBaseColor, uMetallic);
    vec3 F = F0 + (1.0 - F0) * pow(1.0 - VdotH, 5.0);

    vec3 specular = D * G * F / max(4.0 * NdotL * NdotV, 1e-4);
    vec3 diffuse = (1.0 - F) * (1.0 - uMetallic) * uBaseColor / PI;
    vec3 color = uAmbient * uBaseColor + (diffuse + specular) * uLightColor;  // MISTAKE: * N.L missing
    fragColor = vec4(srgb_encode(color), 1.0);
}
