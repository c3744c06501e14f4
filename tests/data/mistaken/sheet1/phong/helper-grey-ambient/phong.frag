#version 330 core
// Student-style submission with one misconception: the ambient light is
// added as it is, not as the light the surface reflects.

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

vec3 shade(vec3 p, vec3 n, vec3 lightPos) {
    vec3 l = normalize(lightPos - p);
    vec3 e = normalize(-p);
    float d = dot(n, l);
    if (d <= 0.0) return vec3(0.0);
    float s = pow(max(dot(reflect(-l, n), e), 0.0), uShininess);
    return uLightColor * (uKd * d + uKs * s);
}

void main() {
    vec3 lightEye = (uView * vec4(uLightPos, 1.0)).xyz;
    vec3 colour = uAmbient;  // MISTAKE: should be uAmbient * uKd
    colour += shade(vPosEye, normalize(vNormalEye), lightEye);
    fragColor = vec4(colour, 1.0);
}
