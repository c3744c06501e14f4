#version 330 core
// Sheet 2, task "lean": fragment shader.
// LEAN mapping: the specular lobe from the filtered first and second moments
// of the bump slopes. As handed out, it writes the flat colour uKd.

// TODO 2: declare the inputs matching the three outputs of lean.vert.

uniform vec3 uCameraPos;        // eye position, world space
uniform vec3 uLightPos;         // point light position, world space
uniform vec3 uLightColor;       // linear RGB
uniform vec3 uAmbient;          // linear RGB ambient light
uniform vec3 uKd;               // diffuse reflectance
uniform vec3 uKs;               // specular reflectance
uniform float uShininess;       // s, the Blinn-Phong exponent of the surface itself
uniform sampler2D uLeanFirst;   // unit 2: B / (2k) + 0.5, 16 bits, linear
uniform sampler2D uLeanSecond;  // unit 3: (Bx², By²) / k², Bx·By / (2k²) + 0.5
uniform float uLeanScale;       // k

layout(location = 0) out vec4 fragColor;

// TODO 3: the tangent frame: Sheet 1's cotangent frame for the world position,
//         uv and the renormalised normal Ng, with its first two columns
//         normalised (T and Bt). A world vector X has the tangent-space
//         coordinates (dot(X, T), dot(X, Bt), dot(X, Ng)).

void main() {
    // TODO 4: decode the filtered moments (see the contract):
    //           B = (texture(uLeanFirst, uv).rg - 0.5) * 2k
    //           M = vec3(t.r, t.g, 2 t.b - 1) * k²,  t = texture(uLeanSecond, uv).rgb
    // TODO 5: the covariance Σ = M - B·Bᵀ with the base roughness 1/uShininess
    //         added to both diagonal entries, and its determinant.
    // TODO 6: L, V and the half vector H = normalize(L + V); h, H in tangent
    //         space; h~ = h.xy / h.z - B; e = h~ᵀ Σ⁻¹ h~;
    //           specular = uKs * exp(-e / 2) / (2π sqrt(det Σ))
    //         where dot(L, Ng) > 0, h.z > 0 and det Σ > 0, else 0.
    // TODO 7: diffuse = uKd * max(dot(N, L), 0) with N the world vector of
    //         normalize(vec3(B, 1)); color = uAmbient * uKd + uLightColor *
    //         (diffuse + specular); write vec4(color, 1.0), not gamma-encoded.
    fragColor = vec4(uKd, 1.0);
}
