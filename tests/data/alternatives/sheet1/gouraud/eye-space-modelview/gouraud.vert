#version 330 core
// Alternative: eye space via one model-view matrix; normals with its own inverse transpose; camera position transformed too.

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
    mat4 modelView = uView * uModel;
    vec4 eyePos = modelView * vec4(aPosition, 1.0);
    gl_Position = uProjection * eyePos;

    vec3 P = eyePos.xyz;
    vec3 N = normalize(transpose(inverse(mat3(modelView))) * aNormal);
    vec3 L = normalize(vec3(uView * vec4(uLightPos, 1.0)) - P);
    vec3 V = normalize(vec3(uView * vec4(uCameraPos, 1.0)) - P);
    vec3 R = reflect(-L, N);

    float NdotL = dot(N, L);
    vec3 specular = vec3(0.0);
    if (NdotL > 0.0) {
        specular = uKs * pow(max(dot(R, V), 0.0), uShininess);
    }
    vColor = uKd * uAmbient + uLightColor * (uKd * max(NdotL, 0.0) + specular);
}
