#version 410 core
layout(location = 0) in vec3 vNormal;
layout(location = 1) in vec3 vWorld;
uniform vec3 uCameraPos;
uniform vec3 uLightPos;
uniform vec3 uAlbedo;
uniform float uRoughness;
uniform float uMetallic;
out vec4 fragColor;

const float PI = 3.14159265;

float ggx(float nh, float a) {
  float a2 = a * a;
  float d = nh * nh * (a2 - 1.0) + 1.0;
  return a2 / (PI * d * d);
}

vec3 fresnel(float vh, vec3 f0) { return f0 + (1.0 - f0) * pow(1.0 - vh, 5.0); }

void main() {
  vec3 N = normalize(vNormal);
  vec3 V = normalize(uCameraPos - vWorld);
  vec3 L = normalize(uLightPos - vWorld);
  vec3 H = normalize(V + L);
  vec3 f0 = mix(vec3(0.04), uAlbedo, uMetallic);
  vec3 F = fresnel(max(dot(V, H), 0.0), f0);
  float D = ggx(max(dot(N, H), 0.0), uRoughness * uRoughness);
  vec3 diffuse = (1.0 - F) * (1.0 - uMetallic) * uAlbedo / PI;
  fragColor = vec4((diffuse + F * D * 0.25) * max(dot(N, L), 0.0), 1.0);
}
