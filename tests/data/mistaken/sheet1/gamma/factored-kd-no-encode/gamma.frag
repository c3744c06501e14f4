#version 330 core
// Student-style submission with one misconception: the albedo is decoded and
// the lighting done in linear space, but the result is written out linear.

in vec3 vPos;
in vec3 vNormal;
in vec2 vUv;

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

void main() {
    vec3 albedo = uKd * pow(texture(uAlbedoMap, vUv).rgb, vec3(uGamma));
    vec3 n = normalize(vNormal);
    vec3 l = normalize(uLightPos - vPos);
    vec3 v = normalize(uCameraPos - vPos);

    float diff = max(dot(n, l), 0.0);
    float spec = dot(n, l) > 0.0 ? pow(max(dot(reflect(-l, n), v), 0.0), uShininess) : 0.0;
    vec3 lit = albedo * (uAmbient + uLightColor * diff) + uLightColor * uKs * spec;

    fragColor.rgb = lit;  // MISTAKE: not encoded with 1 / uGamma
    fragColor.a = 1.0;
}
