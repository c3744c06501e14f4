#version 330 core
// Student-style submission with one misconception: the whole lighting model
// evaluated in the vertex shader (in eye space), only the colour
// interpolated -- Gouraud, not Phong.

layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;

uniform mat4 uModel;
uniform mat4 uView;
uniform mat4 uProjection;
uniform mat3 uNormalMatrix;

uniform vec3 uLightPos;
uniform vec3 uLightColor;
uniform vec3 uAmbient;
uniform vec3 uKd;
uniform vec3 uKs;
uniform float uShininess;

out vec3 shadedColor;

void main() {
    vec4 eye = uView * uModel * vec4(aPosition, 1.0);
    gl_Position = uProjection * eye;

    vec3 n = normalize(mat3(uView) * (uNormalMatrix * aNormal));
    vec3 l = normalize((uView * vec4(uLightPos, 1.0)).xyz - eye.xyz);
    vec3 v = normalize(-eye.xyz);
    float ndotl = dot(n, l);
    vec3 spec = ndotl > 0.0 ? uKs * pow(max(dot(reflect(-l, n), v), 0.0), uShininess) : vec3(0.0);
    shadedColor = uKd * uAmbient + uLightColor * (uKd * max(ndotl, 0.0) + spec);
}
