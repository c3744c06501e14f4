#version 330 core
// Sheet 3, task "envmap" -- correct alternative "hand-written-reflect-refract".
// reflect and refract written out with the formulas of the GLSL
// specification, for a unit incident vector I and unit normal N.
in vec3 vWorld;
in vec3 vNormal;

uniform vec3 uCameraPos;
uniform float uIor;
uniform samplerCube uEnvironment;

layout(location = 0) out vec4 fragColor;

void main() {
    vec3 N = normalize(vNormal);
    vec3 I = normalize(vWorld - uCameraPos);
    float d = dot(N, I);                 // cos of the incidence, negated
    vec3 R = I - 2.0 * d * N;            // mirror I about the surface
    float eta = 1.0 / uIor;              // air into the object
    float k = 1.0 - eta * eta * (1.0 - d * d);
    // k < 0 is total internal reflection; entering a denser medium it never
    // happens, but refract returns the zero vector there, and so does this.
    vec3 T = k < 0.0 ? vec3(0.0) : eta * I - (eta * d + sqrt(k)) * N;
    float f0 = (uIor - 1.0) / (uIor + 1.0);
    f0 *= f0;
    float cosTheta = max(-d, 0.0);
    float F = f0 + (1.0 - f0) * pow(1.0 - cosTheta, 5.0);
    vec3 reflected = texture(uEnvironment, R).rgb;
    vec3 refracted = texture(uEnvironment, T).rgb;
    fragColor = vec4(mix(refracted, reflected, F), 1.0);
}
