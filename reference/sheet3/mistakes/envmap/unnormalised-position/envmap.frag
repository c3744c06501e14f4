#version 330 core
// Sheet 3, task "envmap" -- known mistake "unnormalised-position": the incident vector normalised per vertex and used as interpolated, shorter than 1 inside each triangle, so refract and Schlick's cosine are off.
in vec3 vIncident;
in vec3 vNormal;

uniform float uIor;
uniform samplerCube uEnvironment;

layout(location = 0) out vec4 fragColor;

void main() {
    vec3 N = normalize(vNormal);
    // Not renormalised: reflect only scales with |I|, which the cube map
    // ignores, but refract's formula and the cosine dot(-I, N) assume |I| = 1.
    vec3 I = vIncident;
    vec3 R = reflect(I, N);
    vec3 T = refract(I, N, 1.0 / uIor);
    float f0 = (uIor - 1.0) / (uIor + 1.0);
    f0 *= f0;
    float cosTheta = max(dot(-I, N), 0.0);
    float F = f0 + (1.0 - f0) * pow(1.0 - cosTheta, 5.0);
    vec3 reflected = texture(uEnvironment, R).rgb;
    vec3 refracted = texture(uEnvironment, T).rgb;
    fragColor = vec4(mix(refracted, reflected, F), 1.0);
}
