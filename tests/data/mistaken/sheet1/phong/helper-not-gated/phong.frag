#version 330 core
// Student-style submission with one misconception: the diffuse and specular
// factors in helper functions, where the specular one does not check that
// the light is in front of the surface.

in vec3 vPos;
in vec3 vNrm;

uniform vec3 uCameraPos;
uniform vec3 uLightPos;
uniform vec3 uLightColor;
uniform vec3 uAmbient;
uniform vec3 uKd;
uniform vec3 uKs;
uniform float uShininess;

layout(location = 0) out vec4 fragColor;

float diffuseFactor(vec3 n, vec3 l) {
    return max(dot(n, l), 0.0);
}

// MISTAKE: no "dot(n, l) > 0" test, so the back of the light gets a highlight.
float specularFactor(vec3 n, vec3 l, vec3 v) {
    vec3 r = reflect(-l, n);
    return pow(max(dot(r, v), 0.0), uShininess);
}

void main() {
    vec3 n = normalize(vNrm);
    vec3 l = normalize(uLightPos - vPos);
    vec3 v = normalize(uCameraPos - vPos);

    vec3 ambient = uAmbient * uKd;
    vec3 diffuse = uLightColor * uKd * diffuseFactor(n, l);
    vec3 specular = uLightColor * uKs * specularFactor(n, l, v);
    fragColor = vec4(ambient + diffuse + specular, 1.0);
}
