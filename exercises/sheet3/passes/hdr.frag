#version 330 core
// The scene in linear light, into a float target: diffuse and a sharp
// Blinn-Phong highlight of a bright light, values far above 1 where it
// shines, and a dim sky light from above that keeps the shadow side apart
// from black.
in vec3 vWorld;
in vec3 vNormal;

uniform vec3 uCameraPos;
uniform vec3 uLightPos;
uniform vec3 uLightColor;
uniform vec3 uAmbient;
uniform vec3 uAlbedo;

layout(location = 0) out vec4 fragColor;

void main() {
    vec3 N = normalize(vNormal);
    vec3 L = normalize(uLightPos - vWorld);
    vec3 V = normalize(uCameraPos - vWorld);
    vec3 H = normalize(L + V);
    float diffuse = max(dot(N, L), 0.0);
    float specular = diffuse > 0.0 ? pow(max(dot(N, H), 0.0), 64.0) : 0.0;
    vec3 sky = uAmbient * (0.6 + 0.4 * N.y);
    vec3 color = uAlbedo * (sky + uLightColor * diffuse) + uLightColor * 0.5 * specular;
    fragColor = vec4(color, 1.0);
}
