#version 330 core
// Student-style submission with one misconception: the cotangent frame's
// cross products are taken in the wrong order, so T and B both point
// backwards.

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

void main() {
    vec3 pos = vEyePos;
    vec3 normal = normalize(vEyeNormal);

    vec3 e1 = dFdx(pos);
    vec3 e2 = dFdy(pos);
    vec2 st1 = dFdx(vTexCoord);
    vec2 st2 = dFdy(vTexCoord);
    vec3 c2 = cross(normal, e2);  // MISTAKE: cross(e2, normal)
    vec3 c1 = cross(e1, normal);  // MISTAKE: cross(normal, e1)
    vec3 t = c2 * st1.x + c1 * st2.x;
    vec3 b = c2 * st1.y + c1 * st2.y;
    float k = inversesqrt(max(dot(t, t), dot(b, b)));
    vec3 bumped = normalize(mat3(t * k, b * k, normal) *
                            (2.0 * texture(uNormalMap, vTexCoord).rgb - 1.0));

    vec3 lightEye = (uView * vec4(uLightPos, 1.0)).xyz;
    vec3 l = normalize(lightEye - pos);
    vec3 v = normalize(-pos);
    vec3 n = bumped;
    float ndotl = dot(n, l);
    vec3 spec = ndotl > 0.0 ? uKs * pow(max(dot(reflect(-l, n), v), 0.0), uShininess) : vec3(0.0);
    fragColor = vec4(uAmbient * uKd + uLightColor * (uKd * max(ndotl, 0.0) + spec), 1.0);
}
