#version 330 core
// Student-style submission with two misconceptions: a light power taken
// over from a tutorial scales the light, and the highlight is not gated
// on N·L.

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

const float LIGHT_POWER = 1.8;  // MISTAKE: the sheet's light has no power factor

void main() {
    vec3 n = normalize(vNormalEye);
    vec3 l = normalize((uView * vec4(uLightPos, 1.0)).xyz - vPosEye);
    vec3 v = normalize(-vPosEye);
    vec3 r = reflect(-l, n);
    float lambert = max(dot(n, l), 0.0);
    float phong = pow(max(dot(r, v), 0.0), uShininess);  // MISTAKE: also where N·L < 0
    vec3 light = LIGHT_POWER * uLightColor;
    fragColor = vec4(uAmbient * uKd + light * (uKd * lambert + uKs * phong), 1.0);
}
