#version 330 core
// Sheet 2, task "lean" -- known mistake "plain-normal-mapping": plain normal mapping: Blinn-Phong on the finest level's normal, no covariance.
// LEAN mapping (Olano and Baker, I3D 2010, with the authors' errata): the
// mip-mapped first and second moments of the bump slopes give, at every
// distance, the mean and the covariance of the slopes under the pixel; the
// specular lobe is a Gaussian in slope space with that covariance plus the
// base roughness 1/s of the Blinn-Phong exponent s.

in vec3 vWorldPos;
in vec3 vWorldNormal;
in vec2 vTexCoord;

uniform vec3 uCameraPos;  // world space
uniform vec3 uLightPos;   // world space
uniform vec3 uLightColor;
uniform vec3 uAmbient;
uniform vec3 uKd;
uniform vec3 uKs;
uniform float uShininess;      // s, the Blinn-Phong exponent of the surface itself
uniform sampler2D uLeanFirst;  // unit 2: B / (2 uLeanScale) + 0.5
uniform sampler2D uLeanSecond; // unit 3: (Bx², By²) / uLeanScale², Bx·By / (2 uLeanScale²) + 0.5
uniform float uLeanScale;

layout(location = 0) out vec4 fragColor;

const float PI = 3.14159265358979;

// Scale-invariant cotangent frame of Sheet 1: columns T, B (along increasing
// u, v) and Ng.
mat3 cotangentFrame(vec3 Ng, vec3 p, vec2 uv) {
    vec3 dp1 = dFdx(p);
    vec3 dp2 = dFdy(p);
    vec2 duv1 = dFdx(uv);
    vec2 duv2 = dFdy(uv);
    vec3 dp2perp = cross(dp2, Ng);
    vec3 dp1perp = cross(Ng, dp1);
    vec3 T = dp2perp * duv1.x + dp1perp * duv2.x;
    vec3 B = dp2perp * duv1.y + dp1perp * duv2.y;
    float s = inversesqrt(max(dot(T, T), dot(B, B)));
    return mat3(T * s, B * s, Ng);
}

void main() {
    vec3 P = vWorldPos;
    vec3 Ng = normalize(vWorldNormal);
    vec2 uv = vTexCoord;

    // Tangent frame with unit axes: a world vector X has the tangent-space
    // coordinates (X·T, X·Bt, X·Ng).
    mat3 frame = cotangentFrame(Ng, P, uv);
    vec3 T = normalize(frame[0]);
    vec3 Bt = normalize(frame[1]);

    // Filtered moments. The packing is affine, so the mip chain of the packed
    // values is the mip chain of the moments themselves.
    // MISTAKE: the finest level, as a plain normal map is sampled per pixel
    vec2 B = (textureLod(uLeanFirst, uv, 0.0).rg - 0.5) * (2.0 * uLeanScale);
    vec3 t = texture(uLeanSecond, uv).rgb;
    vec3 M = vec3(t.r, t.g, 2.0 * t.b - 1.0) * (uLeanScale * uLeanScale);

    // Covariance of the slopes under this pixel, plus the base roughness.
    float baseVariance = 1.0 / uShininess;
    float sxx = M.x - B.x * B.x + baseVariance;
    float syy = M.y - B.y * B.y + baseVariance;
    float sxy = M.z - B.x * B.y;
    float det = sxx * syy - sxy * sxy;

    vec3 L = normalize(uLightPos - P);   // towards the light
    vec3 V = normalize(uCameraPos - P);  // towards the eye
    vec3 H = normalize(L + V);

    // The mean normal (Bx, By, 1) for the diffuse term.
    vec3 N = normalize(T * B.x + Bt * B.y + Ng);
    vec3 diffuse = uKd * max(dot(N, L), 0.0);

    // The half vector's slope, relative to the mean slope, and the Gaussian
    // lobe exp(-e/2) / (2 pi sqrt(det)) with e = h~^T inverse(Sigma) h~.
    vec3 h = vec3(dot(H, T), dot(H, Bt), dot(H, Ng));
    vec3 specular = vec3(0.0);
    if (dot(L, Ng) > 0.0 && h.z > 0.0 && det > 0.0) {
        // MISTAKE: normalised Blinn-Phong on the normal, the covariance unused
        specular = uKs * (uShininess / (2.0 * PI)) * pow(max(dot(N, H), 0.0), uShininess);
    }

    vec3 color = uAmbient * uKd + uLightColor * (diffuse + specular);
    fragColor = vec4(color, 1.0);  // linear, not gamma-encoded
}
