#version 330 core
// Student-style submission with one misconception: lighting in eye space
// with the Blinn half vector for the highlight.

in vec3 vPosEye;
in vec3 vNormalEye;

uniform mat4 uView;
uniform vec3 uLightPos;
uniform vec3 uLightColor;
uniform vec3 uAmbient;
uniform vec3 uKd;
uniform vec3 uKs;
uniform float uShininess;

layout(location = 0) out vec4 fragColor;

void main() {
    vec3 N = normalize(vNormalEye);
    vec3 L = normalize((uView * vec4(uLightPos, 1.0)).xyz - vPosEye);
    vec3 V = normalize(-vPosEye);
    vec3 H = normalize(L + V);  // MISTAKE: Blinn half vector instead of reflect(-L, N)

    float NdotL = dot(N, L);
    vec3 diffuse = uKd * max(NdotL, 0.0);
    vec3 specular = vec3(0.0);
    if (NdotL > 0.0) specular = uKs * pow(max(dot(N, H), 0.0), uShininess);
    fragColor = vec4(uAmbient * uKd + uLightColor * (diffuse + specular), 1.0);
}
