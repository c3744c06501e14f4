#version 330 core
// Alternative: R written out as 2 (N.L) N - L, an if for the specular gate, and the MVP product parenthesised right to left.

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
    vec4 p = vec4(aPosition, 1.0);
    gl_Position = uProjection * (uView * (uModel * p));

    vec3 P = (uModel * p).xyz;
    vec3 N = normalize(uNormalMatrix * aNormal);
    vec3 L = normalize(uLightPos - P);
    vec3 V = normalize(uCameraPos - P);

    float NdotL = dot(N, L);
    vec3 R = 2.0 * NdotL * N - L;

    vec3 color = uAmbient * uKd;
    if (NdotL > 0.0) {
        color += uLightColor * (uKd * NdotL + uKs * pow(max(dot(R, V), 0.0), uShininess));
    }
    vColor = color;
}
