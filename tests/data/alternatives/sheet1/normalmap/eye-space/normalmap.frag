#version 330 core
// Alternative: cotangent frame from dFdx/dFdy of the eye-space position, lighting in eye space (V = -P).

in vec3 vEyePos;
in vec3 vEyeNormal;
in vec2 vTexCoord;

uniform mat4 uView;
uniform vec3 uLightPos;
uniform vec3 uLightColor;
uniform vec3 uAmbient;
uniform vec3 uKd;
uniform vec3 uKs;
uniform float uShininess;
uniform sampler2D uNormalMap;

layout(location = 0) out vec4 fragColor;

// A rotation commutes with the cross products, so the eye-space frame is the
// world-space frame rotated by the view.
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
    vec3 P = vEyePos;
    vec3 Ng = normalize(vEyeNormal);
    vec3 n = 2.0 * texture(uNormalMap, vTexCoord).rgb - 1.0;
    vec3 N = normalize(cotangentFrame(Ng, P, vTexCoord) * n);

    vec3 L = normalize((uView * vec4(uLightPos, 1.0)).xyz - P);
    vec3 V = normalize(-P);
    vec3 R = reflect(-L, N);

    float NdotL = dot(N, L);
    vec3 diffuse = uKd * max(NdotL, 0.0);
    vec3 specular = NdotL > 0.0 ? uKs * pow(max(dot(R, V), 0.0), uShininess) : vec3(0.0);

    fragColor = vec4(uAmbient * uKd + uLightColor * (diffuse + specular), 1.0);
}
