#version 330 core
// Alternative: the gate as a mix() with the N.L > 0 test, the terms summed in a different order.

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
    vec3 specular = mix(vec3(0.0), uKs * pow(max(dot(R, V), 0.0), uShininess), bvec3(NdotL > 0.0));
    vec3 diffuse = max(NdotL, 0.0) * uKd;

    fragColor = vec4(uLightColor * specular + uLightColor * diffuse + uKd * uAmbient, 1.0);
}
