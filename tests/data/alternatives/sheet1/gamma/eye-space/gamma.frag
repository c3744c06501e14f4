#version 330 core
// Alternative: lighting in eye space: light and camera positions transformed with uView.

in vec3 vEyePos;
in vec3 vEyeNormal;
in vec2 vTexCoord;

uniform mat4 uView;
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
    vec3 P = vEyePos;
    vec3 N = normalize(vEyeNormal);
    vec3 L = normalize(vec3(uView * vec4(uLightPos, 1.0)) - P);
    vec3 V = normalize(vec3(uView * vec4(uCameraPos, 1.0)) - P);
    vec3 R = reflect(-L, N);

    vec3 kd = uKd * pow(texture(uAlbedoMap, vTexCoord).rgb, vec3(uGamma));
    float NdotL = dot(N, L);
    vec3 diffuse = kd * max(NdotL, 0.0);
    vec3 specular = NdotL > 0.0 ? uKs * pow(max(dot(R, V), 0.0), uShininess) : vec3(0.0);

    vec3 color = uAmbient * kd + uLightColor * (diffuse + specular);
    fragColor = vec4(pow(color, vec3(1.0 / uGamma)), 1.0);
}
