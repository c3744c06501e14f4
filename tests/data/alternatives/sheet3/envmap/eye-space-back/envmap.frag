#version 330 core
// Sheet 3, task "envmap" -- correct alternative "eye-space-back".
// Everything in eye space; angles do not change under a rigid view, so the
// Fresnel weight is the same, and R and T are turned back into world space
// before the look-up, since the cube map holds world directions.
in vec3 vEye;
in vec3 vEyeNormal;

uniform mat4 uInverseView;
uniform float uIor;
uniform samplerCube uEnvironment;

layout(location = 0) out vec4 fragColor;

void main() {
    vec3 N = normalize(vEyeNormal);
    vec3 I = normalize(vEye);  // from the eye (the origin) to the surface
    mat3 toWorld = mat3(uInverseView);
    vec3 R = toWorld * reflect(I, N);
    vec3 T = toWorld * refract(I, N, 1.0 / uIor);
    float f0 = (uIor - 1.0) / (uIor + 1.0);
    f0 *= f0;
    float F = f0 + (1.0 - f0) * pow(1.0 - max(dot(-I, N), 0.0), 5.0);
    fragColor = vec4(mix(texture(uEnvironment, T).rgb, texture(uEnvironment, R).rgb, F), 1.0);
}
