#version 330 core
// Sheet 3, task "envmap" -- known mistake "ior-inverted": refract(I, N, uIor), the ratio n2/n1 where refract wants n1/n2 = 1 / uIor.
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
    // The ray bends away from the normal as if it left the glass into air,
    // and beyond the critical angle refract returns the zero vector.
    vec3 T = refract(I, N, uIor);
    float f0 = (uIor - 1.0) / (uIor + 1.0);
    f0 *= f0;
    float cosTheta = max(dot(-I, N), 0.0);
    float F = f0 + (1.0 - f0) * pow(1.0 - cosTheta, 5.0);
    vec3 reflected = texture(uEnvironment, R).rgb;
    vec3 refracted = texture(uEnvironment, T).rgb;
    fragColor = vec4(mix(refracted, reflected, F), 1.0);
}
