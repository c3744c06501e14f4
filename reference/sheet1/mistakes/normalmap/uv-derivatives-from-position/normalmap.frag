#version 330 core
// Sheet 1, task "normalmap" -- KNOWN MISTAKE "uv-derivatives-from-position": uv derivatives taken from the position.
// Not a solution: the reference with one deliberate misconception, rendered
// to recognise it in student submissions. Derived from the "normalmap" model solution, fragment shader.
// Phong lighting with the normal taken from a tangent-space normal map. The
// tangent frame is the cotangent frame of Schueler ("Normal Mapping Without
// Precomputed Tangents"), built from dFdx/dFdy of position and uv.

in vec3 vWorldPos;
in vec3 vWorldNormal;
in vec2 vTexCoord;

uniform vec3 uCameraPos;  // world space
uniform vec3 uLightPos;   // world space
uniform vec3 uLightColor;
uniform vec3 uAmbient;
uniform vec3 uKd;
uniform vec3 uKs;
uniform float uShininess;
uniform sampler2D uNormalMap;  // unit 0, tangent space, stored linear

layout(location = 0) out vec4 fragColor;

// Scale-invariant cotangent frame: columns T, B (along increasing u, v) and Ng.
mat3 cotangentFrame(vec3 Ng, vec3 p, vec2 uv) {
    // Screen-space derivatives of the world position and of uv.
    vec3 dp1 = dFdx(p);
    vec3 dp2 = dFdy(p);
    vec2 duv1 = dFdx(p).xy;  // MISTAKE: derivatives of the position, not of uv
    vec2 duv2 = dFdy(p).xy;

    // Solve the linear system for the gradients of u and v in the tangent
    // plane (up to the common factor 1/det, which we drop).
    vec3 dp2perp = cross(dp2, Ng);
    vec3 dp1perp = cross(Ng, dp1);
    vec3 T = dp2perp * duv1.x + dp1perp * duv2.x;
    vec3 B = dp2perp * duv1.y + dp1perp * duv2.y;

    // One common scale for T and B: the longer becomes unit length and their
    // ratio is kept, so the result does not depend on the size of the object
    // or of the screen.
    float s = inversesqrt(max(dot(T, T), dot(B, B)));
    return mat3(T * s, B * s, Ng);
}

void main() {
    vec3 P = vWorldPos;
    vec3 Ng = normalize(vWorldNormal);  // renormalised interpolated normal
    vec2 uv = vTexCoord;

    // Decode the tangent-space normal from [0, 1] to [-1, 1] and bring it to
    // world space.
    vec3 nTangent = 2.0 * texture(uNormalMap, uv).rgb - 1.0;
    mat3 TBN = cotangentFrame(Ng, P, uv);
    vec3 N = normalize(TBN * nTangent);

    vec3 L = normalize(uLightPos - P);   // towards the light
    vec3 V = normalize(uCameraPos - P);  // towards the eye
    vec3 R = reflect(-L, N);             // mirror direction of the light

    vec3 kd = uKd;
    float NdotL = dot(N, L);
    vec3 diffuse = kd * max(NdotL, 0.0);
    // No highlight on surfaces that face away from the light.
    vec3 specular = NdotL > 0.0 ? uKs * pow(max(dot(R, V), 0.0), uShininess) : vec3(0.0);

    vec3 color = uAmbient * kd + uLightColor * (diffuse + specular);
    fragColor = vec4(color, 1.0);  // linear, not gamma-encoded
}
