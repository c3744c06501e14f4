#version 330 core
// Alternative: also passes the unnormalised uLightPos - P and uCameraPos - P (affine in P, so interpolation is exact).

layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in vec2 aTexCoord;

uniform mat4 uModel;
uniform mat4 uView;
uniform mat4 uProjection;
uniform mat3 uNormalMatrix;
uniform vec3 uCameraPos;
uniform vec3 uLightPos;

out vec3 vWorldPos;
out vec3 vWorldNormal;
out vec3 vToLight;
out vec3 vToEye;
out vec2 vTexCoord;

void main() {
    vec4 worldPos = uModel * vec4(aPosition, 1.0);
    vWorldPos = worldPos.xyz;
    vWorldNormal = uNormalMatrix * aNormal;
    vToLight = uLightPos - worldPos.xyz;
    vToEye = uCameraPos - worldPos.xyz;
    vTexCoord = aTexCoord;
    gl_Position = uProjection * uView * worldPos;
}
