#version 330 core
// Alternative: [T B] as one matrix product mat2x3(dp2perp, dp1perp) * transpose(mat2(duv1, duv2)); s as 1 / max(|T|, |B|); Ng unnormalised in the crosses.

in vec3 vWorldPos;
in vec3 vWorldNormal;
in vec2 vTexCoord;

uniform vec3 uCameraPos;
uniform vec3 uLightPos;
uniform vec3 uLightColor;
uniform vec3 uAmbient;
uniform vec3 uKd;
uniform vec3 uKs;
uniform float uShininess;
uniform sampler2D uNormalMap;

layout(location = 0) out vec4 fragColor;

void main() {
    vec3 P = vWorldPos;
    vec2 uv = vTexCoord;

    // The interpolated normal's length scales T and B alike, and the common
    // scale factor below removes it; only the third column must be unit length.
    vec3 n0 = vWorldNormal;
    mat2x3 perp = mat2x3(cross(dFdy(P), n0), cross(n0, dFdx(P)));
    mat2 duv = mat2(dFdx(uv), dFdy(uv));  // columns: d(uv)/dx, d(uv)/dy
    mat2x3 TB = perp * transpose(duv);    // columns: T (from u), B (from v)

    float len = max(length(TB[0]), length(TB[1]));
    mat3 TBN = mat3(TB[0] / len, TB[1] / len, normalize(n0));

    vec3 N = normalize(TBN * (2.0 * texture(uNormalMap, uv).rgb - 1.0));
    vec3 L = normalize(uLightPos - P);
    vec3 V = normalize(uCameraPos - P);
    vec3 R = reflect(-L, N);

    float NdotL = dot(N, L);
    vec3 diffuse = uKd * max(NdotL, 0.0);
    vec3 specular = NdotL > 0.0 ? uKs * pow(max(dot(R, V), 0.0), uShininess) : vec3(0.0);

    fragColor = vec4(uAmbient * uKd + uLightColor * (diffuse + specular), 1.0);
}
