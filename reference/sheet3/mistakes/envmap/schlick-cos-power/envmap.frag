#version 330 core
// Sheet 3, task "envmap" -- known mistake "schlick-cos-power": Schlick's term with cos^5 instead of (1 - cos)^5, so the object reflects most head-on and least at the rim.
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
    float cosTheta = max(dot(-I, N), 0.0);
    // The "1 -" is missing: F is 1 head-on (cos = 1) and F0 at grazing angles,
    // the opposite of Fresnel's law.
    float F = f0 + (1.0 - f0) * pow(cosTheta, 5.0);
    vec3 reflected = texture(uEnvironment, R).rgb;
    vec3 refracted = texture(uEnvironment, T).rgb;
    fragColor = vec4(mix(refracted, reflected, F), 1.0);
}
