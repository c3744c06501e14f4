#version 330 core
// Student-style submission with one misconception: lighting in eye space,
// where the view vector is taken as the eye-space position itself (from the
// camera to the point) instead of towards the camera.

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
    vec3 eyePos = (uView * uModel * vec4(aPosition, 1.0)).xyz;
    gl_Position = uProjection * vec4(eyePos, 1.0);

    vec3 N = normalize(mat3(uView) * (uNormalMatrix * aNormal));
    vec3 L = normalize((uView * vec4(uLightPos, 1.0)).xyz - eyePos);
    vec3 V = normalize(eyePos);  // MISTAKE: points away from the camera
    vec3 R = reflect(-L, N);

    float NdotL = dot(N, L);
    vec3 spec = NdotL > 0.0 ? uKs * pow(max(dot(R, V), 0.0), uShininess) : vec3(0.0);
    vColor = uAmbient * uKd + uLightColor * (uKd * max(NdotL, 0.0) + spec);
}
