#version 330 core
// Sheet 3, task "envmap" -- correct alternative "vertex-incident".
// Normalised here, per fragment: a blend of unit vectors would be short.
in vec3 vIncident;
in vec3 vNormal;

uniform float uIor;
uniform samplerCube uEnvironment;

layout(location = 0) out vec4 fragColor;

void main() {
    vec3 N = normalize(vNormal);
    vec3 I = normalize(vIncident);
    vec3 R = reflect(I, N);
    vec3 T = refract(I, N, 1.0 / uIor);
    float f0 = (uIor - 1.0) / (uIor + 1.0);
    f0 *= f0;
    float F = f0 + (1.0 - f0) * pow(1.0 - max(dot(-I, N), 0.0), 5.0);
    fragColor = vec4(mix(texture(uEnvironment, T).rgb, texture(uEnvironment, R).rgb, F), 1.0);
}
