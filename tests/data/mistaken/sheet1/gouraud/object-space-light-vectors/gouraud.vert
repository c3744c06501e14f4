#version 330 core
// Student-style submission with one misconception: the normal matrix
// computed in the shader, but the light and view vectors taken from the
// untransformed vertex position.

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
    gl_Position = uProjection * uView * uModel * vec4(aPosition, 1.0);

    vec3 N = normalize(transpose(inverse(mat3(uModel))) * aNormal);
    vec3 L = normalize(uLightPos - aPosition);   // MISTAKE: aPosition is in object space
    vec3 V = normalize(uCameraPos - aPosition);  // MISTAKE: likewise
    vec3 R = reflect(-L, N);

    float NdotL = dot(N, L);
    float diff = clamp(NdotL, 0.0, 1.0);
    float spec = NdotL > 0.0 ? pow(clamp(dot(R, V), 0.0, 1.0), uShininess) : 0.0;
    vColor = uAmbient * uKd + uLightColor * (uKd * diff + uKs * spec);
}
