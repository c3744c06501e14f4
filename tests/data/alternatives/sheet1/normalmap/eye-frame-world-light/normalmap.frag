#version 330 core
// Alternative: frame built in eye space (dFdx/dFdy of the eye position), the perturbed normal rotated back with transpose(mat3(uView)).

in vec3 vWorldPos;
in vec3 vEyePos;
in vec3 vWorldNormal;
in vec2 vTexCoord;

uniform mat4 uView;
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
    mat3 view = mat3(uView);  // rotation part of the rigid view: its inverse is its transpose
    vec3 NgEye = normalize(view * vWorldNormal);

    vec3 dp1 = dFdx(vEyePos);
    vec3 dp2 = dFdy(vEyePos);
    vec2 duv1 = dFdx(vTexCoord);
    vec2 duv2 = dFdy(vTexCoord);
    vec3 dp2perp = cross(dp2, NgEye);
    vec3 dp1perp = cross(NgEye, dp1);
    vec3 T = dp2perp * duv1.x + dp1perp * duv2.x;
    vec3 B = dp2perp * duv1.y + dp1perp * duv2.y;
    float s = inversesqrt(max(dot(T, T), dot(B, B)));

    vec3 n = 2.0 * texture(uNormalMap, vTexCoord).rgb - 1.0;
    vec3 Neye = normalize(mat3(T * s, B * s, NgEye) * n);
    vec3 N = transpose(view) * Neye;  // back to world space

    vec3 P = vWorldPos;
    vec3 L = normalize(uLightPos - P);
    vec3 V = normalize(uCameraPos - P);
    vec3 R = reflect(-L, N);

    float NdotL = dot(N, L);
    vec3 diffuse = uKd * max(NdotL, 0.0);
    vec3 specular = NdotL > 0.0 ? uKs * pow(max(dot(R, V), 0.0), uShininess) : vec3(0.0);

    fragColor = vec4(uAmbient * uKd + uLightColor * (diffuse + specular), 1.0);
}
