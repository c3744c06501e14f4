#version 330 core
// Student-style submission with one misconception: the diffuse and specular
// factors in helper functions, where the diffuse one returns N.L unclamped.

in vec3 vPos;
in vec3 vNrm;

uniform vec3 uCameraPos;
uniform vec3 uLightPos;
uniform vec3 uLightColor;
uniform vec3 uAmbient;
uniform vec3 uKd;
uniform vec3 uKs;
uniform float uShininess;

layout(location = 0) out vec4 fragColor;

// MISTAKE: negative where the light is behind, which darkens below ambient.
float diffuseFactor(vec3 n, vec3 l) {
    return dot(n, l);
}

float specularFactor(vec3 n, vec3 l, vec3 v) {
    if (dot(n, l) <= 0.0) return 0.0;
    return pow(max(dot(reflect(-l, n), v), 0.0), uShininess);
}

void main() {
    vec3 n = normalize(vNrm);
    vec3 l = normalize(uLightPos - vPos);
    vec3 v = normalize(uCameraPos - vPos);
    vec3 color = uKd * (uAmbient + uLightColor * diffuseFactor(n, l)) +
                 uLightColor * uKs * specularFactor(n, l, v);
    fragColor = vec4(color, 1.0);
}
