#version 330 core
// Alternative: kd factored out, kd (ambient + light N.L) + light ks (R.V)^n; the output written as rgb then alpha.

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
    vec3 N = normalize(vNormal);
    vec3 L = normalize(uLightPos - vPos);
    vec3 V = normalize(uCameraPos - vPos);

    vec3 linearAlbedo = pow(texture(uAlbedoMap, vUv).rgb, vec3(uGamma));
    vec3 kd = uKd * linearAlbedo;

    float NdotL = dot(N, L);
    float lobe = NdotL > 0.0 ? pow(max(dot(reflect(-L, N), V), 0.0), uShininess) : 0.0;
    vec3 linearColor = kd * (uAmbient + uLightColor * max(NdotL, 0.0)) + uLightColor * uKs * lobe;

    fragColor.rgb = pow(linearColor, vec3(1.0 / uGamma));
    fragColor.a = 1.0;
}
