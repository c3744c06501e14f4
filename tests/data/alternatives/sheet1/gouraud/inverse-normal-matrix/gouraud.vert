#version 330 core
// Alternative: the normal matrix computed in the shader as transpose(inverse(mat3(uModel))); N.L clamped with clamp().

layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;

uniform mat4 uModel;
uniform mat4 uView;
uniform mat4 uProjection;

uniform vec3 uCameraPos;
uniform vec3 uLightPos;
uniform vec3 uLightColor;
uniform vec3 uAmbient;
uniform vec3 uKd;
uniform vec3 uKs;
uniform float uShininess;

out vec3 vColor;

void main() {
    vec3 P = vec3(uModel * vec4(aPosition, 1.0));
    gl_Position = uProjection * uView * vec4(P, 1.0);

    mat3 normalMatrix = transpose(inverse(mat3(uModel)));
    vec3 N = normalize(normalMatrix * aNormal);
    vec3 L = normalize(uLightPos - P);
    vec3 V = normalize(uCameraPos - P);
    vec3 R = reflect(-L, N);

    float NdotL = dot(N, L);
    // N and L are unit vectors, so clamping to [0, 1] is the same as max(., 0).
    float diff = clamp(NdotL, 0.0, 1.0);
    float spec = NdotL > 0.0 ? pow(clamp(dot(R, V), 0.0, 1.0), uShininess) : 0.0;

    vColor = uAmbient * uKd + uLightColor * (uKd * diff + uKs * spec);
}
