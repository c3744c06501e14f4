#version 330 core
// Sheet 3, task "microfacet" -- correct alternative "eye-space".
// The whole BRDF in eye space: the camera sits at the origin, so
// V = normalize(-P), and the light is carried there by uView. Every dot
// product is the same as in world space, since uView is rigid.
in vec3 vEyePos;
in vec3 vEyeNormal;

uniform mat4 uView;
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
    vec3 lightEye = (uView * vec4(uLightPos, 1.0)).xyz;
    vec3 N = normalize(vEyeNormal);
    vec3 V = normalize(-vEyePos);
    vec3 L = normalize(lightEye - vEyePos);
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
    float G = NdotL / (NdotL * (1.0 - k) + k) * (NdotV / (NdotV * (1.0 - k) + k));
    vec3 F0 = mix(vec3(0.04), uBaseColor, uMetallic);
    vec3 F = F0 + (1.0 - F0) * pow(1.0 - VdotH, 5.0);

    vec3 specular = D * G * F / max(4.0 * NdotL * NdotV, 1e-4);
    vec3 diffuse = (1.0 - F) * (1.0 - uMetallic) * uBaseColor / PI;
    vec3 color = uAmbient * uBaseColor + (diffuse + specular) * uLightColor * NdotL;
    fragColor = vec4(srgb_encode(color), 1.0);
}
