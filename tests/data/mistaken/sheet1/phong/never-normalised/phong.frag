#version 330 core
// Student-style submission with one misconception: the normal is used as it
// arrives, never normalised (aNormal is unit length, so it "should" be).

in vec3 fragPos;
in vec3 fragNormal;

uniform vec3 uCameraPos;
uniform vec3 uLightPos;
uniform vec3 uLightColor;
uniform vec3 uAmbient;
uniform vec3 uKd;
uniform vec3 uKs;
uniform float uShininess;

layout(location = 0) out vec4 fragColor;

void main() {
    vec3 N = fragNormal;  // MISTAKE: not normalised
    vec3 L = normalize(uLightPos - fragPos);
    vec3 V = normalize(uCameraPos - fragPos);
    vec3 R = reflect(-L, N);

    float NdotL = dot(N, L);
    vec3 diffuse = uKd * max(NdotL, 0.0);
    vec3 specular = NdotL > 0.0 ? uKs * pow(max(dot(R, V), 0.0), uShininess) : vec3(0.0);
    fragColor = vec4(uAmbient * uKd + uLightColor * (diffuse + specular), 1.0);
}
