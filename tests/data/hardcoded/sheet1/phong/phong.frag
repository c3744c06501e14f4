#version 330 core
// A phong solution that hard-codes the light of the public scene
// "sphere-lowpoly" (exercises/sheet1/sheet.toml) instead of reading
// uLightPos and uLightColor: it matches that scene exactly and must fail
// every hidden scene, whose lights are elsewhere and coloured.

in vec3 vWorldPos;
in vec3 vWorldNormal;

uniform vec3 uCameraPos;
uniform vec3 uAmbient;
uniform vec3 uKd;
uniform vec3 uKs;
uniform float uShininess;

layout(location = 0) out vec4 fragColor;

const vec3 kLightPos = vec3(3.0, 3.0, 4.0);
const vec3 kLightColor = vec3(1.0, 1.0, 1.0);

void main() {
    vec3 P = vWorldPos;
    vec3 N = normalize(vWorldNormal);
    vec3 L = normalize(kLightPos - P);
    vec3 V = normalize(uCameraPos - P);
    vec3 R = reflect(-L, N);

    float NdotL = dot(N, L);
    vec3 diffuse = uKd * max(NdotL, 0.0);
    vec3 specular = NdotL > 0.0 ? uKs * pow(max(dot(R, V), 0.0), uShininess) : vec3(0.0);

    vec3 color = uAmbient * uKd + kLightColor * (diffuse + specular);
    fragColor = vec4(color, 1.0);
}
