#version 330 core
// Alternative: N.L clamped with clamp(), the gate as 1 - step(N.L, 0), encode exponent as vec3(1.0) / uGamma.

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

void main() {
    vec3 P = vWorldPos;
    vec3 N = normalize(vWorldNormal);
    vec3 L = normalize(uLightPos - P);
    vec3 V = normalize(uCameraPos - P);
    vec3 R = reflect(-L, N);

    vec3 albedo = pow(texture(uAlbedoMap, vTexCoord).rgb, vec3(uGamma));
    vec3 kd = albedo * uKd;

    float NdotL = dot(N, L);
    float diff = clamp(NdotL, 0.0, 1.0);
    float spec = (1.0 - step(NdotL, 0.0)) * pow(max(dot(R, V), 0.0), uShininess);

    vec3 color = kd * uAmbient + uLightColor * (kd * diff + uKs * spec);
    fragColor = vec4(pow(color, vec3(1.0) / uGamma), 1.0);
}
