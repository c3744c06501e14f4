#version 330 core
// Alternative: lighting in eye space (P, N and the light transformed with uView; the eye sits at the origin, so V = -P).

layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;

uniform mat4 uModel;
uniform mat4 uView;
uniform mat4 uProjection;
uniform mat3 uNormalMatrix;

uniform vec3 uLightPos;
uniform vec3 uLightColor;
uniform vec3 uAmbient;
uniform vec3 uKd;
uniform vec3 uKs;
uniform float uShininess;

out vec3 vColor;

void main() {
    vec4 eyePos = uView * (uModel * vec4(aPosition, 1.0));
    gl_Position = uProjection * eyePos;

    vec3 P = eyePos.xyz;
    // The view matrix is rigid, so its upper 3x3 maps world normals to eye normals.
    vec3 N = normalize(mat3(uView) * (uNormalMatrix * aNormal));
    vec3 lightEye = (uView * vec4(uLightPos, 1.0)).xyz;

    vec3 L = normalize(lightEye - P);
    vec3 V = normalize(-P);
    vec3 R = reflect(-L, N);

    float NdotL = dot(N, L);
    vec3 diffuse = uKd * max(NdotL, 0.0);
    vec3 specular = NdotL > 0.0 ? uKs * pow(max(dot(R, V), 0.0), uShininess) : vec3(0.0);

    vColor = uAmbient * uKd + uLightColor * (diffuse + specular);
}
