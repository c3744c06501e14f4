#version 330 core
// Alternative: diffuse and specular factors in helper functions, kd factored out: kd (ambient + light N.L) + light ks (R.V)^n.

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

float lambert(vec3 N, vec3 L) {
    return max(dot(N, L), 0.0);
}

float phongLobe(vec3 N, vec3 L, vec3 V, float n) {
    if (dot(N, L) <= 0.0) return 0.0;  // no highlight facing away from the light
    return pow(max(dot(reflect(-L, N), V), 0.0), n);
}

void main() {
    vec3 N = normalize(vWorldNormal);
    vec3 L = normalize(uLightPos - vWorldPos);
    vec3 V = normalize(uCameraPos - vWorldPos);

    vec3 color = uKd * (uAmbient + uLightColor * lambert(N, L))
               + uLightColor * uKs * phongLobe(N, L, V, uShininess);
    fragColor = vec4(color, 1.0);
}
