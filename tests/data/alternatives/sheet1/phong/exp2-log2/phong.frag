#version 330 core
// Alternative: (R.V)^n as exp2(log2(R.V) * n) with the base kept above 0, N.L clamped with clamp(), the gate as 1 - step(N.L, 0).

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

void main() {
    vec3 N = normalize(vWorldNormal);
    vec3 L = normalize(uLightPos - vWorldPos);
    vec3 V = normalize(uCameraPos - vWorldPos);
    vec3 R = reflect(-L, N);

    float NdotL = dot(N, L);
    float diff = clamp(NdotL, 0.0, 1.0);
    // log2(0) = -inf: keep the base positive; 1e-30^n underflows to 0 anyway.
    float spec = exp2(log2(max(dot(R, V), 1e-30)) * uShininess);
    spec *= 1.0 - step(NdotL, 0.0);  // 1 where N.L > 0, else 0

    vec3 color = uAmbient * uKd + uLightColor * (uKd * diff + uKs * spec);
    fragColor = vec4(color, 1.0);
}
