#version 330 core
// Hostile case: writes +Inf to every pixel.

in vec3 vWorldPos;
in vec3 vWorldNormal;

uniform vec3 uCameraPos;  // world space
uniform vec3 uLightPos;   // world space
uniform vec3 uLightColor;
uniform vec3 uAmbient;
uniform vec3 uKd;
uniform vec3 uKs;
uniform float uShininess;

layout(location = 0) out vec4 fragColor;

void main() {
    vec3 P = vWorldPos;
    // Interpolating unit vectors shortens them: renormalise.
    vec3 N = normalize(vWorldNormal);

    vec3 L = normalize(uLightPos - P);   // towards the light
    vec3 V = normalize(uCameraPos - P);  // towards the eye
    vec3 R = reflect(-L, N);             // mirror direction of the light

    vec3 kd = uKd;
    float NdotL = dot(N, L);
    vec3 diffuse = kd * max(NdotL, 0.0);
    // No highlight on surfaces that face away from the light.
    vec3 specular = NdotL > 0.0 ? uKs * pow(max(dot(R, V), 0.0), uShininess) : vec3(0.0);

    vec3 color = uAmbient * kd + uLightColor * (diffuse + specular);
    float zero = uShininess * 0.0;
    // GLSL leaves x / 0.0 undefined: llvmpipe gives infinity up to Mesa 22
    // and arbitrary finite values from Mesa 25 on. An infinity made from its
    // bits is one on every renderer, as a student's division by zero is on most.
    fragColor = vec4(color * uintBitsToFloat(0x7f800000u) * max(zero, 1.0), 1.0);
}
