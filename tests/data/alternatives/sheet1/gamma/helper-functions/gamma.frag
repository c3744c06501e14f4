#version 330 core
// Alternative: decode/encode in helper functions with a precomputed 1/gamma; R written out as 2 (N.L) N - L.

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

vec3 toLinear(vec3 encoded) {
    return pow(encoded, vec3(uGamma));
}

vec3 toDisplay(vec3 linear) {
    float invGamma = 1.0 / uGamma;
    return pow(linear, vec3(invGamma));
}

void main() {
    vec3 N = normalize(vWorldNormal);
    vec3 L = normalize(uLightPos - vWorldPos);
    vec3 V = normalize(uCameraPos - vWorldPos);

    vec3 kd = uKd * toLinear(texture(uAlbedoMap, vTexCoord).rgb);
    float NdotL = dot(N, L);
    vec3 R = 2.0 * NdotL * N - L;

    vec3 color = uAmbient * kd;
    if (NdotL > 0.0) {
        color += uLightColor * (kd * NdotL + uKs * pow(max(dot(R, V), 0.0), uShininess));
    }
    fragColor = vec4(toDisplay(color), 1.0);
}
