#version 330 core
// Student-style submission with two misconceptions: a point light with a
// tutorial's attenuation constants, and the Blinn half vector for the
// highlight.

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

struct PointLight {
    vec3 position;
    vec3 colour;
    float constant;
    float linear;
    float quadratic;
};

vec3 pointLight(PointLight light, vec3 p, vec3 n, vec3 v) {
    vec3 l = light.position - p;
    float d = length(l);
    l /= d;
    // MISTAKE: the sheet's light is not attenuated
    float attenuation = 1.0 / (light.constant + light.linear * d + light.quadratic * d * d);
    vec3 h = normalize(l + v);  // MISTAKE: Blinn half vector
    float lambert = max(dot(n, l), 0.0);
    float spec = lambert > 0.0 ? pow(max(dot(n, h), 0.0), uShininess) : 0.0;
    return attenuation * light.colour * (uKd * lambert + uKs * spec);
}

void main() {
    PointLight light = PointLight((uView * vec4(uLightPos, 1.0)).xyz, uLightColor, 1.0, 0.09, 0.032);
    vec3 n = normalize(vNormalEye);
    vec3 v = normalize(-vPosEye);
    fragColor = vec4(uAmbient * uKd + pointLight(light, vPosEye, n, v), 1.0);
}
