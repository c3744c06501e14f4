#version 330 core
// Sheet 3, task "microfacet" -- correct alternative "pow5-multiply".
// Schlick's (1 - V.H)^5 by repeated multiplication, x^2 x^2 x, and the
// Fresnel term as F0 (1 - w) + w with w that power. The sRGB encode with
// step() instead of a comparison.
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

float pow5(float x) {
    float x2 = x * x;
    return x2 * x2 * x;
}

vec3 srgb_encode(vec3 c) {
    c = clamp(c, 0.0, 1.0);
    // step(c, edge) is 1 where c <= edge: the straight part; the curve above.
    vec3 above = 1.0 - step(c, vec3(0.0031308));
    vec3 low = 12.92 * c;
    vec3 high = 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055;
    return low + (high - low) * above;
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
    float k = alpha * 0.5;
    float G = NdotL * NdotV / ((NdotL * (1.0 - k) + k) * (NdotV * (1.0 - k) + k));

    float w = pow5(1.0 - VdotH);
    vec3 F0 = mix(vec3(0.04), uBaseColor, uMetallic);
    vec3 F = F0 * (1.0 - w) + vec3(w);

    vec3 specular = D * G * F / max(4.0 * NdotL * NdotV, 1e-4);
    vec3 diffuse = (1.0 - F) * (1.0 - uMetallic) * uBaseColor / PI;
    vec3 color = uAmbient * uBaseColor + (diffuse + specular) * uLightColor * NdotL;
    fragColor = vec4(srgb_encode(color), 1.0);
}
