#version 330 core
// Sheet 3, task "envmap" -- known mistake "eye-space": R and T computed in eye space and looked up in the cube map as they are, without turning them back to world space with mat3(uInverseView).
in vec3 vEye;
in vec3 vEyeNormal;

uniform float uIor;
uniform samplerCube uEnvironment;

layout(location = 0) out vec4 fragColor;

void main() {
    vec3 N = normalize(vEyeNormal);
    vec3 I = normalize(vEye);  // the eye sits at the origin of eye space
    vec3 R = reflect(I, N);
    vec3 T = refract(I, N, 1.0 / uIor);
    float f0 = (uIor - 1.0) / (uIor + 1.0);
    f0 *= f0;
    float cosTheta = max(dot(-I, N), 0.0);
    float F = f0 + (1.0 - f0) * pow(1.0 - cosTheta, 5.0);
    // The cube map is indexed by world-space directions: these eye-space
    // vectors see the environment turned with the camera.
    vec3 reflected = texture(uEnvironment, R).rgb;
    vec3 refracted = texture(uEnvironment, T).rgb;
    fragColor = vec4(mix(refracted, reflected, F), 1.0);
}
