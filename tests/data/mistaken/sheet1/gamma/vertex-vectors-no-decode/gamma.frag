#version 330 core
// Student-style submission with one misconception: the output is encoded,
// but the sRGB texel is used as linear reflectance without decoding it.

in vec3 toLight;
in vec3 toCamera;
in vec3 normal;
in vec2 uv;

uniform vec3 uLightColor;
uniform vec3 uAmbient;
uniform vec3 uKd;
uniform vec3 uKs;
uniform float uShininess;
uniform sampler2D uAlbedoMap;
uniform float uGamma;

layout(location = 0) out vec4 fragColor;

void main() {
    vec3 N = normalize(normal);
    vec3 L = normalize(toLight);
    vec3 V = normalize(toCamera);

    vec3 albedo = uKd * texture(uAlbedoMap, uv).rgb;  // MISTAKE: still sRGB-encoded
    float NdotL = dot(N, L);
    vec3 linear = albedo * uAmbient;
    if (NdotL > 0.0) {
        vec3 R = reflect(-L, N);
        linear += uLightColor * (albedo * NdotL + uKs * pow(max(dot(R, V), 0.0), uShininess));
    }
    fragColor = vec4(pow(linear, vec3(1.0 / uGamma)), 1.0);
}
