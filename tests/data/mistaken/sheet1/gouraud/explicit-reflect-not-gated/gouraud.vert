#version 330 core
// Student-style submission with one misconception: R written out by hand,
// and the highlight added everywhere, also where the light is behind.

layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;

uniform mat4 uModel;
uniform mat4 uView;
uniform mat4 uProjection;
uniform mat3 uNormalMatrix;

uniform vec3 uCameraPos;
uniform vec3 uLightPos;
uniform vec3 uLightColor;
uniform vec3 uAmbient;
uniform vec3 uKd;
uniform vec3 uKs;
uniform float uShininess;

out vec3 vColor;

void main() {
    vec4 p = uModel * vec4(aPosition, 1.0);
    gl_Position = uProjection * uView * p;

    vec3 normal = normalize(uNormalMatrix * aNormal);
    vec3 lightDir = normalize(uLightPos - p.xyz);
    vec3 viewDir = normalize(uCameraPos - p.xyz);
    float cosTheta = dot(normal, lightDir);
    vec3 reflected = 2.0 * cosTheta * normal - lightDir;

    vec3 ambient = uAmbient * uKd;
    vec3 diffuse = uLightColor * uKd * max(cosTheta, 0.0);
    // MISTAKE: not restricted to cosTheta > 0
    vec3 specular = uLightColor * uKs * pow(max(dot(reflected, viewDir), 0.0), uShininess);
    vColor = ambient + diffuse + specular;
}
