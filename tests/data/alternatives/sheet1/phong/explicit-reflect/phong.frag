#version 330 core
// Alternative: R written out as 2 (N.L) N - L and the specular term gated with an if.

in vec3 vWorldPos;
in vec3 vWorldNormal;

uniform vec3 uCameraPos;
uniform vec3 uLightPos;
uniform vec3 uLightColor;
uniform vec3 uAmbient;
uniform vec3 uKd;
uniform vec3 uKs;
uniform float uShininess;

layout(location = 0) out vec4 fragColor;

void main() {
    vec3 N = normalize(vWorldNormal);
    vec3 L = normalize(uLightPos - vWorldPos);
    vec3 V = normalize(uCameraPos - vWorldPos);

    float NdotL = dot(N, L);
    vec3 color = uAmbient * uKd + uLightColor * uKd * max(NdotL, 0.0);
    if (NdotL > 0.0) {
        vec3 R = 2.0 * NdotL * N - L;
        color += uLightColor * uKs * pow(max(dot(R, V), 0.0), uShininess);
    }
    fragColor = vec4(color, 1.0);
}
