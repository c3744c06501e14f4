#version 330 core
in vec3 vPosition;
in vec3 vNormal;
in vec2 vUv;

uniform vec3 uLightPosition;
uniform vec3 uLightColor;
uniform vec3 uKd;
uniform vec3 uKs;
uniform float uShininess;
uniform sampler2D uAlbedo;

out vec4 fragColor;

vec3 blinn_phong(vec3 N, vec3 L, vec3 V, vec3 albedo) {
  vec3 H = normalize(L + V);
  float diffuse = max(dot(N, L), 0.0);
  float specular = diffuse > 0.0 ? pow(max(dot(N, H), 0.0), uShininess) : 0.0;
  return uLightColor * (uKd * albedo * diffuse + uKs * specular);
}

void main() {
  vec3 N = normalize(vNormal);
  vec3 L = normalize(uLightPosition - vPosition);
  vec3 V = normalize(-vPosition);
  vec3 albedo = texture(uAlbedo, vUv).rgb;
  fragColor = vec4(blinn_phong(N, L, V, albedo), 1.0);
}
