#version 330 core
// Alternative: lighting in eye space: the light position transformed with uView, V = -P since the eye is at the origin.

in vec3 vEyePos;
in vec3 vEyeNormal;

uniform mat4 uView;
uniform vec3 uLightPos;
uniform vec3 uLightColor;
uniform vec3 uAmbient;
uniform vec3 uKd;
uniform vec3 uKs;
uniform float uShininess;

layout(location = 0) out vec4 fragColor;

void main() {
    vec3 P = vEyePos;
    vec3 N = normalize(vEyeNormal);
    vec3 lightEye = (uView * vec4(uLightPos, 1.0)).xyz;

    vec3 L = normalize(lightEye - P);
    vec3 V = normalize(-P);
    vec3 R = reflect(-L, N);

    float NdotL = dot(N, L);
    vec3 diffuse = uKd * max(NdotL, 0.0);
    vec3 specular = NdotL > 0.0 ? uKs * pow(max(dot(R, V), 0.0), uShininess) : vec3(0.0);

    fragColor = vec4(uAmbient * uKd + uLightColor * (diffuse + specular), 1.0);
}
