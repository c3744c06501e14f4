#version 450 core
layout(location = 0) in vec2 vUv;
layout(binding = 0) uniform sampler2D gAlbedo;
layout(binding = 1) uniform sampler2D gNormal;
layout(binding = 2) uniform sampler2D gDepth;
layout(std140, binding = 0) uniform Light {
  vec4 position;
  vec4 color;
  mat4 inverseViewProjection;
} uLight;
layout(location = 0) out vec4 fragColor;

vec3 world_position(vec2 uv, float depth) {
  vec4 clip = vec4(uv * 2.0 - 1.0, depth * 2.0 - 1.0, 1.0);
  vec4 world = uLight.inverseViewProjection * clip;
  return world.xyz / world.w;
}

void main() {
  vec3 albedo = texture(gAlbedo, vUv).rgb;
  vec3 N = normalize(texture(gNormal, vUv).xyz * 2.0 - 1.0);
  vec3 P = world_position(vUv, texture(gDepth, vUv).r);
  vec3 L = uLight.position.xyz - P;
  float attenuation = 1.0 / (1.0 + dot(L, L));
  fragColor = vec4(albedo * uLight.color.rgb * max(dot(N, normalize(L)), 0.0) * attenuation,
                   1.0);
}
