#version 330 core
// Sheet 3, task "shadowmap": fragment shader.
// Diffuse lighting, darkened where the shadow map says the light is blocked.
// As handed out, it writes the flat colour uAlbedo.

// TODO 2: declare the inputs matching the outputs of shadowmap.vert.

uniform vec3 uLightPos;       // the spot light, world space
uniform vec3 uLightColor;     // linear RGB
uniform vec3 uAmbient;        // linear RGB ambient light
uniform vec3 uAlbedo;         // diffuse reflectance
uniform sampler2D uShadowMap; // depth seen from the light, 0..1 in .r, nearest

layout(location = 0) out vec4 fragColor;

// TODO 3: float lit_share(float NdotL)
//         p = c.xyz / c.w * 0.5 + 0.5 with c the light clip-space position;
//         return 1 outside the light's view (p.xy outside [0, 1], p.z > 1);
//         bias = clamp(0.003 * tan(acos(NdotL)), 0.002, 0.02);
//         texel = 1 / vec2(textureSize(uShadowMap, 0));
//         the share of the 3x3 samples at p.xy + vec2(x, y) * texel with
//         p.z - bias <= texture(uShadowMap, ...).r.

void main() {
    // TODO 4: N, L and NdotL = max(dot(N, L), 0);
    //         color = uAmbient * uAlbedo
    //               + uLightColor * uAlbedo * NdotL * lit_share(NdotL);
    //         write vec4(color, 1.0).
    fragColor = vec4(uAlbedo, 1.0);
}
