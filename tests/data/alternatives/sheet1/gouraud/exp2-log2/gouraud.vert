#version 330 core
// Alternative: the Phong power as exp2(log2(x) * n) (x guarded away from 0), and the gate as 1 - step(N.L, 0).

layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;

uniform mat4 uModel;
uniform mat4 uView;
uniform mat4 uProjection;
uniform mat3 uNormalMatrix;

uniform vec3 uCameraPos;
uniform vec3 uLightPos;
uniform vec3 uLightColor;
uniform vec3 uAmbient;
uniform vec3 uKd;
uniform vec3 uKs;
uniform float uShininess;

out vec3 vColor;

void main() {
    vec4 worldPos = uModel * vec4(aPosition, 1.0);
    gl_Position = uProjection * uView * worldPos;

    vec3 P = worldPos.xyz;
    vec3 N = normalize(uNormalMatrix * aNormal);
    vec3 L = normalize(uLightPos - P);
    vec3 V = normalize(uCameraPos - P);
    vec3 R = reflect(-L, N);

    float NdotL = dot(N, L);
    // log2(0) is -inf: keep the base positive; 1e-30^n underflows to 0 anyway.
    float RdotV = max(dot(R, V), 1e-30);
    float phong = exp2(log2(RdotV) * uShininess);
    float lit = 1.0 - step(NdotL, 0.0);  // 1 where N.L > 0, else 0

    vColor = uAmbient * uKd + uLightColor * (uKd * max(NdotL, 0.0) + lit * uKs * phong);
}
