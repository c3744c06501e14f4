#version 330 core
// Alternative: the lighting model in a helper function, with kd factored out: kd (ambient + light N.L) + light ks (R.V)^n.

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

// P: surface point, N: unit normal, both in world space.
vec3 shade(vec3 P, vec3 N, vec3 kd) {
    vec3 toLight = normalize(uLightPos - P);
    vec3 toEye = normalize(uCameraPos - P);
    float NdotL = dot(N, toLight);
    if (NdotL <= 0.0) {
        return kd * uAmbient;  // back to the light: ambient only
    }
    float RdotV = max(dot(reflect(-toLight, N), toEye), 0.0);
    return kd * (uAmbient + uLightColor * NdotL) + uLightColor * uKs * pow(RdotV, uShininess);
}

void main() {
    mat4 mvp = uProjection * uView * uModel;
    gl_Position = mvp * vec4(aPosition, 1.0);
    vec3 worldPos = (uModel * vec4(aPosition, 1.0)).xyz;
    vColor = shade(worldPos, normalize(uNormalMatrix * aNormal), uKd);
}
