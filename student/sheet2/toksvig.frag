#version 330 core
// Sheet 2, task "toksvig": fragment shader.
// Toksvig's filtering: the exponent lowered where the mip-averaged normal is
// short. As handed out, it writes the flat colour uKd.

// TODO 2: declare the inputs matching the three outputs of toksvig.vert.

uniform vec3 uCameraPos;       // eye position, world space
uniform vec3 uLightPos;        // point light position, world space
uniform vec3 uLightColor;      // linear RGB
uniform vec3 uAmbient;         // linear RGB ambient light
uniform vec3 uKd;              // diffuse reflectance
uniform vec3 uKs;              // specular reflectance
uniform float uShininess;      // s
uniform sampler2D uNormalMap;  // unit 0: n * 0.5 + 0.5, 16 bits, mip levels average the normals

layout(location = 0) out vec4 fragColor;

// TODO 3: the tangent frame, as in lean.frag.

void main() {
    // TODO 4: the filtered normal N̄ = 2 * texture(uNormalMap, uv).rgb - 1, NOT
    //         renormalised; a = min(length(N̄), 1); N the normalised world
    //         vector of N̄.
    // TODO 5: s' = s a / (a + s (1 - a)) with s = uShininess.
    // TODO 6: H = normalize(L + V);
    //           specular = uKs * s' / (2π) * max(dot(N, H), 0)^s'  where dot(L, Ng) > 0
    //           diffuse  = uKd * max(dot(N, L), 0)
    //         color = uAmbient * uKd + uLightColor * (diffuse + specular);
    //         write vec4(color, 1.0), not gamma-encoded.
    fragColor = vec4(uKd, 1.0);
}
