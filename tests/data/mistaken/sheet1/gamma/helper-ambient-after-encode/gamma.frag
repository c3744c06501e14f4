#version 330 core
// Student-style submission with one misconception: decode and encode in
// helper functions, but only the light's contribution is encoded; the
// ambient term is added to the display colour afterwards.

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

vec3 srgbToLinear(vec3 c) { return pow(c, vec3(uGamma)); }
vec3 linearToSrgb(vec3 c) { return pow(c, vec3(1.0 / uGamma)); }

void main() {
    vec3 N = normalize(vWorldNormal);
    vec3 L = normalize(uLightPos - vWorldPos);
    vec3 V = normalize(uCameraPos - vWorldPos);
    vec3 albedo = uKd * srgbToLinear(texture(uAlbedoMap, vTexCoord).rgb);

    float NdotL = max(dot(N, L), 0.0);
    float spec = dot(N, L) > 0.0 ? pow(max(dot(reflect(-L, N), V), 0.0), uShininess) : 0.0;
    vec3 direct = uLightColor * (albedo * NdotL + uKs * spec);

    vec3 ambient = uAmbient * albedo;
    fragColor = vec4(linearToSrgb(direct) + ambient, 1.0);  // MISTAKE: ambient after encoding
}
