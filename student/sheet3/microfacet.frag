#version 330 core
// Sheet 3, task "microfacet": fragment shader.
// Cook-Torrance: GGX distribution, Smith-Schlick geometry, Schlick's
// Fresnel. As handed out, it writes the base colour, unlit.

// TODO 2: declare the inputs matching the outputs of microfacet.vert.

uniform vec3 uCameraPos;   // eye position, world space
uniform vec3 uLightPos;    // point light position, world space
uniform vec3 uLightColor;  // linear RGB radiance, no falloff
uniform vec3 uAmbient;     // linear RGB ambient light
uniform vec3 uBaseColor;   // linear
uniform float uMetallic;   // 0 to 1
uniform float uRoughness;  // perceptual roughness r; alpha = r * r

layout(location = 0) out vec4 fragColor;

const float PI = 3.14159265358979;

void main() {
    // TODO 3: N, V, L, H = normalize(L + V) and the dot products, each
    //         clamped below at 0.
    // TODO 4: D = alpha^2 / (PI * ((N.H)^2 (alpha^2 - 1) + 1)^2);
    //         k = alpha / 2, G1(x) = x / (x (1 - k) + k), G = G1(N.L) G1(N.V);
    //         F0 = mix(vec3(0.04), uBaseColor, uMetallic);
    //         F = F0 + (1 - F0) (1 - V.H)^5.
    // TODO 5: specular = D G F / max(4 (N.L)(N.V), 0.0001);
    //         diffuse = (1 - F)(1 - uMetallic) uBaseColor / PI;
    //         color = uAmbient * uBaseColor
    //               + (diffuse + specular) * uLightColor * (N.L).
    // TODO 6: write the sRGB encode of clamp(color, 0, 1) (README.md).
    fragColor = vec4(uBaseColor, 1.0);
}
