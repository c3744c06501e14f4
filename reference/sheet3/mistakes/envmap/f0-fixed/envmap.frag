#version 330 core
// Sheet 3, task "envmap" -- known mistake "f0-fixed": F0 = 0.04 for every material, the value of glass (n = 1.5), not ((uIor - 1) / (uIor + 1))^2.
in vec3 vWorld;
in vec3 vNormal;

uniform vec3 uCameraPos;
uniform float uIor;
uniform samplerCube uEnvironment;

layout(location = 0) out vec4 fragColor;

void main() {
    vec3 N = normalize(vNormal);
    vec3 I = normalize(vWorld - uCameraPos);  // from the eye to the surface
    vec3 R = reflect(I, N);
    vec3 T = refract(I, N, 1.0 / uIor);
    // The usual dielectric F0 of microfacet shading, right for glass only:
    // diamond (n = 2.42) reflects 17% head-on, water (n = 1.33) 2%.
    float f0 = 0.04;
    float cosTheta = max(dot(-I, N), 0.0);
    float F = f0 + (1.0 - f0) * pow(1.0 - cosTheta, 5.0);
    vec3 reflected = texture(uEnvironment, R).rgb;
    vec3 refracted = texture(uEnvironment, T).rgb;
    fragColor = vec4(mix(refracted, reflected, F), 1.0);
}
