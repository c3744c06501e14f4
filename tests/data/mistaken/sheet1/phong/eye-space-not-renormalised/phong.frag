#version 330 core
// Student-style submission with one misconception: lighting in eye space
// with the normal as it arrives from the rasteriser, assuming that a unit
// normal per vertex stays unit length when interpolated.

in vec3 vPosEye;
in vec3 vNormalEye;

uniform mat4 uView;
uniform vec3 uLightPos;
uniform vec3 uLightColor;
uniform vec3 uAmbient;
uniform vec3 uKd;
uniform vec3 uKs;
uniform float uShininess;

layout(location = 0) out vec4 fragColor;

void main() {
    vec3 n = vNormalEye;  // MISTAKE: not renormalised
    vec3 lightEye = vec3(uView * vec4(uLightPos, 1.0));
    vec3 l = normalize(lightEye - vPosEye);
    vec3 v = normalize(-vPosEye);
    vec3 r = reflect(-l, n);

    float nl = dot(n, l);
    vec3 color = uAmbient * uKd + uLightColor * uKd * max(nl, 0.0);
    if (nl > 0.0) color += uLightColor * uKs * pow(max(dot(r, v), 0.0), uShininess);
    fragColor = vec4(color, 1.0);
}
