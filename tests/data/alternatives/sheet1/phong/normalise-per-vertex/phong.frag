#version 330 core
// Alternative: identical to the reference but for the comments; the difference is in the vertex shader.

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
    vec3 P = vWorldPos;
    vec3 N = normalize(vWorldNormal);
    vec3 L = normalize(uLightPos - P);
    vec3 V = normalize(uCameraPos - P);
    vec3 R = reflect(-L, N);

    float NdotL = dot(N, L);
    vec3 diffuse = uKd * max(NdotL, 0.0);
    vec3 specular = NdotL > 0.0 ? uKs * pow(max(dot(R, V), 0.0), uShininess) : vec3(0.0);

    vec3 color = uAmbient * uKd + uLightColor * (diffuse + specular);
    fragColor = vec4(color, 1.0);
}
