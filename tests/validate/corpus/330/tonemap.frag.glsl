#version 330 core
in vec2 vUv;
uniform sampler2D uHdr;
uniform float uExposure;
out vec4 fragColor;

vec3 aces(vec3 x) {
  const float a = 2.51, b = 0.03, c = 2.43, d = 0.59, e = 0.14;
  return clamp((x * (a * x + b)) / (x * (c * x + d) + e), 0.0, 1.0);
}

void main() {
  vec3 hdr = texture(uHdr, vUv).rgb * uExposure;
  fragColor = vec4(pow(aces(hdr), vec3(1.0 / 2.2)), 1.0);
}
