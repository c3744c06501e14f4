#version 330 core
// Alternative: L and V normalised from the interpolated vertex-shader vectors; no position needed here.

in vec3 vToLight;
in vec3 vToEye;
in vec3 vNormal;
in vec2 vTexCoord;

uniform vec3 uLightColor;
uniform vec3 uAmbient;
uniform vec3 uKd;
uniform vec3 uKs;
uniform float uShininess;
uniform sampler2D uAlbedoMap;
uniform float uGamma;

layout(location = 0) out vec4 fragColor;

void main() {
    vec3 N = normalize(vNormal);
    vec3 L = normalize(vToLight);
    vec3 V = normalize(vToEye);
    vec3 R = reflect(-L, N);

    vec3 kd = uKd * pow(texture(uAlbedoMap, vTexCoord).rgb, vec3(uGamma));
    float NdotL = dot(N, L);
    vec3 diffuse = kd * max(NdotL, 0.0);
    vec3 specular = NdotL > 0.0 ? uKs * pow(max(dot(R, V), 0.0), uShininess) : vec3(0.0);

    vec3 color = uAmbient * kd + uLightColor * (diffuse + specular);
    fragColor = vec4(pow(color, vec3(1.0 / uGamma)), 1.0);
}
