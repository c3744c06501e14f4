#version 330 core
// Sheet 3, task "envmap" -- known mistake "wrong-f0": F0 = (n - 1) / (n + 1), not squared, so glass reflects 20% head-on instead of 4%.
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
    // The ratio of the amplitudes, where Schlick's F0 is the ratio of the
    // reflected power: its square.
    float f0 = (uIor - 1.0) / (uIor + 1.0);
    float cosTheta = max(dot(-I, N), 0.0);
    float F = f0 + (1.0 - f0) * pow(1.0 - cosTheta, 5.0);
    vec3 reflected = texture(uEnvironment, R).rgb;
    vec3 refracted = texture(uEnvironment, T).rgb;
    fragColor = vec4(mix(refracted, reflected, F), 1.0);
}
