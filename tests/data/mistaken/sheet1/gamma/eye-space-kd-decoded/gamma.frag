#version 330 core
// Student-style submission with one misconception: lighting in eye space,
// with the whole material colour (uKd times the texel) decoded, as if uKd
// were sRGB-encoded too.

in vec3 vEyePos;
in vec3 vEyeNormal;
in vec2 vTexCoord;

uniform mat4 uView;
uniform vec3 uLightPos;
uniform vec3 uLightColor;
uniform vec3 uAmbient;
uniform vec3 uKd;
uniform vec3 uKs;
uniform float uShininess;
uniform sampler2D uAlbedoMap;
uniform float uGamma;

layout(location = 0) out vec4 fragColor;

void main() {
    vec3 baseColor = uKd * texture(uAlbedoMap, vTexCoord).rgb;
    vec3 diffuseColor = pow(baseColor, vec3(uGamma));  // MISTAKE: uKd is linear already

    vec3 N = normalize(vEyeNormal);
    vec3 L = normalize((uView * vec4(uLightPos, 1.0)).xyz - vEyePos);
    vec3 V = normalize(-vEyePos);
    vec3 R = reflect(-L, N);
    float NdotL = dot(N, L);

    vec3 linearColor = uAmbient * diffuseColor + uLightColor * diffuseColor * max(NdotL, 0.0);
    if (NdotL > 0.0) linearColor += uLightColor * uKs * pow(max(dot(R, V), 0.0), uShininess);
    fragColor = vec4(pow(linearColor, vec3(1.0 / uGamma)), 1.0);
}
