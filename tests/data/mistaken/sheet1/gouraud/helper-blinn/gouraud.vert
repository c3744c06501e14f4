#version 330 core
// Student-style submission with one misconception: the highlight uses the
// Blinn half vector between light and eye instead of the reflected light.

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

vec3 lighting(vec3 pos, vec3 nrm) {
    vec3 toLight = normalize(uLightPos - pos);
    vec3 toEye = normalize(uCameraPos - pos);
    vec3 halfway = normalize(toLight + toEye);  // MISTAKE: Blinn instead of Phong

    float lambert = dot(nrm, toLight);
    vec3 result = uKd * uAmbient;
    if (lambert > 0.0) {
        float spec = pow(max(dot(nrm, halfway), 0.0), uShininess);
        result += uLightColor * (uKd * lambert + uKs * spec);
    }
    return result;
}

void main() {
    vec4 world = uModel * vec4(aPosition, 1.0);
    gl_Position = uProjection * (uView * world);
    vColor = lighting(world.xyz, normalize(uNormalMatrix * aNormal));
}
