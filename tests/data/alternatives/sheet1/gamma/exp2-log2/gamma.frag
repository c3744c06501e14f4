#version 330 core
// Alternative: every power as exp2(log2(x) * y) (bases kept above 0): decode, Phong lobe and encode.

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

    // log2(0) = -inf: keep every base positive; the tiny floor changes nothing visible.
    const float tiny = 1e-30;
    vec3 texel = texture(uAlbedoMap, vTexCoord).rgb;
    vec3 kd = uKd * exp2(log2(max(texel, tiny)) * uGamma);

    float NdotL = dot(N, L);
    vec3 diffuse = kd * max(NdotL, 0.0);
    vec3 specular = NdotL > 0.0 ? uKs * exp2(log2(max(dot(R, V), tiny)) * uShininess) : vec3(0.0);

    vec3 color = uAmbient * kd + uLightColor * (diffuse + specular);
    fragColor = vec4(exp2(log2(max(color, tiny)) / uGamma), 1.0);
}
