#version 330 core
// Sheet 3, task "envmap" -- known mistake "fresnel-dot-sign": Schlick's cosine taken as max(dot(I, N), 0), which is 0 on every visible point, so F = 1 and the object is a mirror.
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
    float f0 = (uIor - 1.0) / (uIor + 1.0);
    f0 *= f0;
    // I points into the surface, so dot(I, N) is negative wherever the
    // camera sees the front: the cosine needs -I.
    float cosTheta = max(dot(I, N), 0.0);
    float F = f0 + (1.0 - f0) * pow(1.0 - cosTheta, 5.0);
    vec3 reflected = texture(uEnvironment, R).rgb;
    vec3 refracted = texture(uEnvironment, T).rgb;
    fragColor = vec4(mix(refracted, reflected, F), 1.0);
}
