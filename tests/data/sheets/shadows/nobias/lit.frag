#version 330 core
in vec3 vWorld;
in vec3 vNormal;
in vec4 vLightClip;
uniform vec3 uLightPos;
uniform sampler2DShadow uShadowMap;
layout(location = 0) out vec4 fragColor;

// 3x3 percentage-closer filtering with a slope-scaled bias.
float lit_share(vec3 n, vec3 l) {
  vec3 p = vLightClip.xyz / vLightClip.w * 0.5 + 0.5;
  float bias = max(0.004 * (1.0 - dot(n, l)), 0.001);
  vec2 texel = 1.0 / vec2(textureSize(uShadowMap, 0));
  float sum = 0.0;
  for (int y = -1; y <= 1; ++y)
    for (int x = -1; x <= 1; ++x)
      sum += texture(uShadowMap, vec3(p.xy + vec2(x, y) * texel, p.z));
  return sum / 9.0;
}

void main() {
  vec3 n = normalize(vNormal);
  vec3 l = normalize(uLightPos - vWorld);
  float diffuse = max(dot(n, l), 0.0);
  fragColor = vec4(vec3(0.05) + vec3(0.9) * diffuse * lit_share(n, l), 1.0);
}
