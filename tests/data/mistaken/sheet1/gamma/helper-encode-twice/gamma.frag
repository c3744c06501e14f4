#version 330 core
// Student-style submission with one misconception: the shading helper
// returns a display-ready (encoded) colour, and main encodes it again.

in vec3 vWorldPos;
in vec3 vWorldNormal;
in vec2 vTexCoord;

uniform vec3 uCameraPos;
uniform vec3 uLightPos;
uniform vec3 uLightColor;
uniform vec3 uAmbient;
uniform vec3 uKd;
uniform vec3 uKs;
uniform float uShininess;
uniform sampler2D uAlbedoMap;
uniform float uGamma;

layout(location = 0) out vec4 fragColor;

vec3 gammaCorrect(vec3 c) {
    return pow(c, vec3(1.0 / uGamma));
}

vec3 shade(vec3 P, vec3 N, vec3 albedo) {
    vec3 L = normalize(uLightPos - P);
    vec3 V = normalize(uCameraPos - P);
    float NdotL = dot(N, L);
    vec3 c = uAmbient * albedo;
    if (NdotL > 0.0) {
        vec3 R = 2.0 * NdotL * N - L;
        c += uLightColor * (albedo * NdotL + uKs * pow(max(dot(R, V), 0.0), uShininess));
    }
    return gammaCorrect(c);
}

void main() {
    vec3 albedo = uKd * pow(texture(uAlbedoMap, vTexCoord).rgb, vec3(uGamma));
    vec3 color = shade(vWorldPos, normalize(vWorldNormal), albedo);
    fragColor = vec4(gammaCorrect(color), 1.0);  // MISTAKE: shade() already encoded
}
