#version 330 core
// Student-style submission with one misconception: lighting in eye space,
// but the ambient term is left out.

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

out vec3 vColor;

void main() {
    vec4 posEye = uView * uModel * vec4(aPosition, 1.0);
    gl_Position = uProjection * posEye;

    vec3 n = normalize(mat3(uView) * uNormalMatrix * aNormal);
    vec3 l = normalize(vec3(uView * vec4(uLightPos, 1.0)) - posEye.xyz);
    vec3 e = normalize(-posEye.xyz);  // the camera sits at the origin
    vec3 r = reflect(-l, n);

    float diff = max(dot(n, l), 0.0);
    float spec = 0.0;
    if (dot(n, l) > 0.0) spec = pow(max(dot(r, e), 0.0), uShininess);

    vColor = uLightColor * (uKd * diff + uKs * spec);  // MISTAKE: no uAmbient * uKd
}
