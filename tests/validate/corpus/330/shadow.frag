#version 330
in vec4 vLightSpace;
in vec3 vNormal;
uniform sampler2DShadow uShadowMap;
uniform vec3 uLightDir;
layout(location = 0) out vec4 color;

float shadow_factor(vec4 p) {
  vec3 ndc = p.xyz / p.w * 0.5 + 0.5;
  float sum = 0.0;
  for (int x = -1; x <= 1; ++x) {
    for (int y = -1; y <= 1; ++y) {
      vec2 offset = vec2(x, y) / vec2(textureSize(uShadowMap, 0));
      sum += texture(uShadowMap, vec3(ndc.xy + offset, ndc.z - 0.002));
    }
  }
  return sum / 9.0;
}

void main() {
  float d = max(dot(normalize(vNormal), -uLightDir), 0.0);
  color = vec4(vec3(0.1 + 0.9 * d * shadow_factor(vLightSpace)), 1.0);
}
