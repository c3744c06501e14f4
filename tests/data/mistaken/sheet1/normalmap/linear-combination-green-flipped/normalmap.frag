#version 330 core
// Student-style submission with one misconception: the perturbed normal as
// n.x T + n.y B + n.z Ng, with the map read in the DirectX convention (green
// pointing down).

in vec3 vPosition;
in vec3 vNormal;
in vec2 vUv;

uniform vec3 uCameraPos;
uniform vec3 uLightPos;
uniform vec3 uLightColor;
uniform vec3 uAmbient;
uniform vec3 uKd;
uniform vec3 uKs;
uniform float uShininess;
uniform sampler2D uNormalMap;

layout(location = 0) out vec4 fragColor;

vec3 unpackNormal(vec3 rgb) {
    vec3 n = rgb * 2.0 - 1.0;
    n.y = -n.y;  // MISTAKE: the map follows OpenGL, +Y along increasing v
    return n;
}

void main() {
    vec3 geomN = normalize(vNormal);

    vec3 dpx = dFdx(vPosition);
    vec3 dpy = dFdy(vPosition);
    vec2 dtx = dFdx(vUv);
    vec2 dty = dFdy(vUv);
    vec3 px = cross(geomN, dpx);
    vec3 py = cross(dpy, geomN);
    vec3 tangent = py * dtx.x + px * dty.x;
    vec3 bitangent = py * dtx.y + px * dty.y;
    float scale = inversesqrt(max(dot(tangent, tangent), dot(bitangent, bitangent)));

    vec3 m = unpackNormal(texture(uNormalMap, vUv).rgb);
    vec3 N = normalize(m.x * scale * tangent + m.y * scale * bitangent + m.z * geomN);

    vec3 L = normalize(uLightPos - vPosition);
    vec3 V = normalize(uCameraPos - vPosition);
    float NdotL = dot(N, L);
    vec3 color = uKd * uAmbient + uLightColor * uKd * max(NdotL, 0.0);
    if (NdotL > 0.0) {
        color += uLightColor * uKs * pow(max(dot(reflect(-L, N), V), 0.0), uShininess);
    }
    fragColor = vec4(color, 1.0);
}
