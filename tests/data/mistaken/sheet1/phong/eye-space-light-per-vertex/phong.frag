#version 330 core
// Student-style submission with one misconception: the light direction
// comes interpolated from the vertices instead of from the fragment's
// position.

in vec3 vPosEye;
in vec3 vNormalEye;
in vec3 vToLight;

uniform vec3 uLightColor;
uniform vec3 uAmbient;
uniform vec3 uKd;
uniform vec3 uKs;
uniform float uShininess;

layout(location = 0) out vec4 fragColor;

void main() {
    vec3 N = normalize(vNormalEye);
    vec3 L = normalize(vToLight);
    vec3 V = normalize(-vPosEye);
    float NdotL = dot(N, L);
    vec3 colour = uAmbient * uKd + uLightColor * uKd * max(NdotL, 0.0);
    if (NdotL > 0.0)
        colour += uLightColor * uKs * pow(max(dot(reflect(-L, N), V), 0.0), uShininess);
    fragColor = vec4(colour, 1.0);
}
