#version 330 core
// Alternative: normalises the interpolated light and view vectors from the vertex shader; no position needed here.

in vec3 vToLight;
in vec3 vToEye;
in vec3 vNormal;

uniform vec3 uLightColor;
uniform vec3 uAmbient;
uniform vec3 uKd;
uniform vec3 uKs;
uniform float uShininess;

layout(location = 0) out vec4 fragColor;

void main() {
    vec3 N = normalize(vNormal);
    vec3 L = normalize(vToLight);
    vec3 V = normalize(vToEye);
    vec3 R = reflect(-L, N);

    float NdotL = dot(N, L);
    vec3 diffuse = uKd * max(NdotL, 0.0);
    vec3 specular = NdotL > 0.0 ? uKs * pow(max(dot(R, V), 0.0), uShininess) : vec3(0.0);

    fragColor = vec4(uAmbient * uKd + uLightColor * (diffuse + specular), 1.0);
}
