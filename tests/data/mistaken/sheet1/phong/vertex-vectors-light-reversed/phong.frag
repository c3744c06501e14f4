#version 330 core
// Student-style submission: normalises the interpolated vectors and lights
// each fragment.

in vec3 vLightDir;
in vec3 vViewDir;
in vec3 vNormal;

uniform vec3 uLightColor;
uniform vec3 uAmbient;
uniform vec3 uKd;
uniform vec3 uKs;
uniform float uShininess;

layout(location = 0) out vec4 fragColor;

void main() {
    vec3 N = normalize(vNormal);
    vec3 L = normalize(vLightDir);
    vec3 V = normalize(vViewDir);

    float lambert = dot(N, L);
    vec3 color = uKd * uAmbient;
    if (lambert > 0.0) {
        vec3 R = reflect(-L, N);
        color += uLightColor * (uKd * lambert + uKs * pow(max(dot(R, V), 0.0), uShininess));
    }
    fragColor = vec4(color, 1.0);
}
