#version 330 core
// Student-style submission with one misconception: the frame as one matrix
// product, with the columns of the result read in the wrong order (the
// first is the gradient of u, i.e. T, not B).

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
    vec3 Ng = normalize(vWorldNormal);
    vec3 p = vWorldPos;
    vec2 uv = vTexCoord;

    mat2x3 dpPerp = mat2x3(cross(dFdy(p), Ng), cross(Ng, dFdx(p)));
    mat2 dUv = mat2(dFdx(uv), dFdy(uv));
    mat2x3 frame = dpPerp * transpose(dUv);
    vec3 B = frame[0];  // MISTAKE: frame[0] is T
    vec3 T = frame[1];

    float invLen = 1.0 / max(length(T), length(B));
    mat3 TBN = mat3(T * invLen, B * invLen, Ng);
    vec3 N = normalize(TBN * (2.0 * texture(uNormalMap, uv).rgb - 1.0));

    vec3 L = normalize(uLightPos - p);
    vec3 V = normalize(uCameraPos - p);
    float d = dot(N, L);
    vec3 specular = vec3(0.0);
    if (d > 0.0) specular = uKs * pow(max(dot(reflect(-L, N), V), 0.0), uShininess);
    fragColor = vec4(uKd * uAmbient + uLightColor * (uKd * max(d, 0.0) + specular), 1.0);
}
