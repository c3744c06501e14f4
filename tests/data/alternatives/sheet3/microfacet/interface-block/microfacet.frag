#version 330 core
// Sheet 3, task "microfacet" -- correct alternative "interface-block".
// The vertex outputs come in an interface block; the BRDF is split into one
// function per factor that returns the light's whole contribution.
in Surface {
    vec3 position;
    vec3 normal;
} fs_in;

uniform vec3 uCameraPos;
uniform vec3 uLightPos;
uniform vec3 uLightColor;
uniform vec3 uAmbient;
uniform vec3 uBaseColor;
uniform float uMetallic;
uniform float uRoughness;

layout(location = 0) out vec4 fragColor;

const float PI = 3.14159265358979;

struct Material {
    vec3 base;
    float metallic;
    float alpha;
};

float D_ggx(float NdotH, float alpha) {
    float a2 = alpha * alpha;
    float t = (NdotH * a2 - NdotH) * NdotH + 1.0;
    return a2 / (PI * t * t);
}

float G_smith(float NdotL, float NdotV, float alpha) {
    float k = alpha / 2.0;
    float gl = NdotL / (NdotL * (1.0 - k) + k);
    float gv = NdotV / (NdotV * (1.0 - k) + k);
    return gl * gv;
}

vec3 F_schlick(float VdotH, vec3 F0) {
    return F0 + (vec3(1.0) - F0) * pow(1.0 - VdotH, 5.0);
}

vec3 shade(Material m, vec3 N, vec3 V, vec3 L) {
    vec3 H = normalize(V + L);
    float NdotL = max(dot(N, L), 0.0);
    float NdotV = max(dot(N, V), 0.0);
    float NdotH = max(dot(N, H), 0.0);
    float VdotH = max(dot(H, V), 0.0);
    vec3 F = F_schlick(VdotH, mix(vec3(0.04), m.base, m.metallic));
    vec3 specular = D_ggx(NdotH, m.alpha) * G_smith(NdotL, NdotV, m.alpha) * F
                  / max(4.0 * NdotL * NdotV, 1e-4);
    vec3 diffuse = (1.0 - F) * (1.0 - m.metallic) * m.base / PI;
    return (diffuse + specular) * NdotL;
}

vec3 srgb_encode(vec3 c) {
    c = clamp(c, 0.0, 1.0);
    return mix(1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055, 12.92 * c,
               lessThanEqual(c, vec3(0.0031308)));
}

void main() {
    Material m = Material(uBaseColor, uMetallic, uRoughness * uRoughness);
    vec3 N = normalize(fs_in.normal);
    vec3 V = normalize(uCameraPos - fs_in.position);
    vec3 L = normalize(uLightPos - fs_in.position);
    vec3 color = uAmbient * uBaseColor + shade(m, N, V, L) * uLightColor;
    fragColor = vec4(srgb_encode(color), 1.0);
}
