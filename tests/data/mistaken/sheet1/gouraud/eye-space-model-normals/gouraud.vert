#version 330 core
// Student-style submission with one misconception: lighting in eye space
// with one model-view matrix, whose upper 3x3 also transforms the normals.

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
    mat4 mv = uView * uModel;
    vec4 eyePosition = mv * vec4(aPosition, 1.0);
    gl_Position = uProjection * eyePosition;

    vec3 P = eyePosition.xyz;
    vec3 N = normalize(mat3(mv) * aNormal);  // MISTAKE: not the inverse transpose
    vec3 L = normalize((uView * vec4(uLightPos, 1.0)).xyz - P);
    vec3 V = normalize((uView * vec4(uCameraPos, 1.0)).xyz - P);

    float NdotL = dot(N, L);
    vec3 color = uKd * uAmbient + uLightColor * uKd * max(NdotL, 0.0);
    if (NdotL > 0.0) {
        color += uLightColor * uKs * pow(max(dot(reflect(-L, N), V), 0.0), uShininess);
    }
    vColor = color;
}
