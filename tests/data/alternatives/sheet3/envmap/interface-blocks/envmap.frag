#version 330 core
// Sheet 3, task "envmap" -- correct alternative "interface-blocks".
// The block matches by its name, Surface; the instance name may differ.
in Surface {
    vec3 position;
    vec3 normal;
} s;

uniform vec3 uCameraPos;
uniform float uIor;
uniform samplerCube uEnvironment;

layout(location = 0) out vec4 fragColor;

vec3 lookUp(vec3 direction) {
    return texture(uEnvironment, direction).rgb;
}

float schlick(float cosTheta, float n) {
    float r = (n - 1.0) / (n + 1.0);
    float f0 = r * r;
    return f0 + (1.0 - f0) * pow(1.0 - cosTheta, 5.0);
}

void main() {
    vec3 N = normalize(s.normal);
    vec3 I = normalize(s.position - uCameraPos);
    float F = schlick(max(dot(-I, N), 0.0), uIor);
    vec3 color = (1.0 - F) * lookUp(refract(I, N, 1.0 / uIor)) + F * lookUp(reflect(I, N));
    fragColor = vec4(color, 1.0);
}
