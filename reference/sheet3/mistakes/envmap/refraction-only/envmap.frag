#version 330 core
// Sheet 3, task "envmap" -- known mistake "refraction-only": only the refracted look-up is written; the reflection and Schlick's Fresnel are left out.
in vec3 vWorld;
in vec3 vNormal;

uniform vec3 uCameraPos;
uniform float uIor;
uniform samplerCube uEnvironment;

layout(location = 0) out vec4 fragColor;

void main() {
    vec3 N = normalize(vNormal);
    vec3 I = normalize(vWorld - uCameraPos);  // from the eye to the surface
    vec3 T = refract(I, N, 1.0 / uIor);
    // Glass taken as fully transparent: no reflected light at all, not even
    // at the grazing rim where F approaches 1.
    fragColor = vec4(texture(uEnvironment, T).rgb, 1.0);
}
