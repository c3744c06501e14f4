#version 330 core
// Sheet 3, task "envmap" -- correct alternative "fragment-transform".
in vec3 vObject;
in vec3 vObjectNormal;

uniform mat4 uModel;
uniform mat3 uNormalMatrix;
uniform vec3 uCameraPos;
uniform float uIor;
uniform samplerCube uEnvironment;

layout(location = 0) out vec4 fragColor;

void main() {
    vec3 P = (uModel * vec4(vObject, 1.0)).xyz;
    vec3 N = normalize(uNormalMatrix * vObjectNormal);
    vec3 I = normalize(P - uCameraPos);
    vec3 R = reflect(I, N);
    vec3 T = refract(I, N, 1.0 / uIor);
    float f0 = pow((uIor - 1.0) / (uIor + 1.0), 2.0);
    float F = f0 + (1.0 - f0) * pow(1.0 - max(dot(-I, N), 0.0), 5.0);
    fragColor = vec4(mix(texture(uEnvironment, T).rgb, texture(uEnvironment, R).rgb, F), 1.0);
}
