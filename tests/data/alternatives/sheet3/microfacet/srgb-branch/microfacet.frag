#version 330 core
// Sheet 3, task "microfacet" -- correct alternative "srgb-branch".
// The sRGB encode one channel at a time with an if, and the whole BRDF
// inlined in main().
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

float srgb(float c) {
    c = clamp(c, 0.0, 1.0);
    if (c <= 0.0031308) {
        return 12.92 * c;
    }
    return 1.055 * pow(c, 1.0 / 2.4) - 0.055;
}

void main() {
    vec3 N = normalize(vNormal);
    vec3 V = normalize(uCameraPos - vWorld);
    vec3 L = normalize(uLightPos - vWorld);
    vec3 H = normalize(L + V);
    float NdotL = clamp(dot(N, L), 0.0, 1.0);
    float NdotV = clamp(dot(N, V), 0.0, 1.0);
    float NdotH = clamp(dot(N, H), 0.0, 1.0);
    float VdotH = clamp(dot(V, H), 0.0, 1.0);

    float r = uRoughness;
    float a2 = r * r * r * r;                       // alpha^2 = r^4
    float t = 1.0 + NdotH * NdotH * (a2 - 1.0);
    float D = a2 / (PI * t * t);
    float k = 0.5 * r * r;
    float G = (NdotL / (NdotL * (1.0 - k) + k)) * (NdotV / (NdotV * (1.0 - k) + k));

    vec3 color = uAmbient * uBaseColor;
    vec3 F0 = mix(vec3(0.04), uBaseColor, uMetallic);
    if (NdotL > 0.0) {
        // Where N.L is 0 the light adds nothing: the contract's sum times N.L.
        vec3 F = F0 + (1.0 - F0) * pow(1.0 - VdotH, 5.0);
        vec3 specular = D * G * F / max(4.0 * NdotL * NdotV, 1e-4);
        vec3 diffuse = (1.0 - F) * (1.0 - uMetallic) * uBaseColor / PI;
        color += (diffuse + specular) * uLightColor * NdotL;
    }
    fragColor = vec4(srgb(color.r), srgb(color.g), srgb(color.b), 1.0);
}
