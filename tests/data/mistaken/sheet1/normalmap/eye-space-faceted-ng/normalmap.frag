#version 330 core
// Student-style submission with one misconception: the cotangent frame in
// eye space, with the surface normal taken from the position derivatives
// (the flat triangle normal) instead of the interpolated vertex normal.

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

mat3 tangentFrame(vec3 pos, vec2 uv) {
    vec3 dx = dFdx(pos);
    vec3 dy = dFdy(pos);
    vec3 n = normalize(cross(dx, dy));  // MISTAKE: faceted; vEyeNormal is the smooth one
    vec2 dUVx = dFdx(uv);
    vec2 dUVy = dFdy(uv);
    vec3 perpY = cross(dy, n);
    vec3 perpX = cross(n, dx);
    vec3 t = perpY * dUVx.x + perpX * dUVy.x;
    vec3 b = perpY * dUVx.y + perpX * dUVy.y;
    float s = inversesqrt(max(dot(t, t), dot(b, b)));
    return mat3(t * s, b * s, n);
}

void main() {
    vec3 texN = texture(uNormalMap, vTexCoord).xyz * 2.0 - 1.0;
    vec3 N = normalize(tangentFrame(vEyePos, vTexCoord) * texN);

    vec3 L = normalize(vec3(uView * vec4(uLightPos, 1.0)) - vEyePos);
    vec3 V = normalize(-vEyePos);
    vec3 R = reflect(-L, N);
    float NdotL = dot(N, L);
    vec3 diffuse = uKd * max(NdotL, 0.0);
    vec3 specular = NdotL > 0.0 ? uKs * pow(max(dot(R, V), 0.0), uShininess) : vec3(0.0);
    fragColor = vec4(uAmbient * uKd + uLightColor * (diffuse + specular), 1.0);
}
