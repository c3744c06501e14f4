#version 330 core
// Sheet 3, task "envmap" -- correct alternative "fresnel-multiplied".
// Schlick's fifth power by repeated multiplication, F0 as a quotient of
// squares, and the mix written out as a linear blend.
in vec3 vWorld;
in vec3 vNormal;

uniform vec3 uCameraPos;
uniform float uIor;
uniform samplerCube uEnvironment;

layout(location = 0) out vec4 fragColor;

void main() {
    vec3 N = normalize(vNormal);
    vec3 V = normalize(uCameraPos - vWorld);  // towards the eye: I = -V
    vec3 R = reflect(-V, N);
    vec3 T = refract(-V, N, 1.0 / uIor);
    float num = uIor - 1.0;
    float den = uIor + 1.0;
    float f0 = (num * num) / (den * den);
    float m = 1.0 - clamp(dot(V, N), 0.0, 1.0);
    float m2 = m * m;
    float F = f0 + (1.0 - f0) * (m2 * m2 * m);
    vec3 reflected = texture(uEnvironment, R).rgb;
    vec3 refracted = texture(uEnvironment, T).rgb;
    fragColor = vec4(refracted + F * (reflected - refracted), 1.0);
}
