#version 120
uniform vec3 uLightPos;
uniform vec3 uKd;
uniform vec3 uKs;
uniform float uShininess;
varying vec3 vNormal;
varying vec3 vEyePos;

const vec3 kAmbient = vec3(0.05);

void main() {
  vec3 N = normalize(vNormal);
  vec3 L = normalize(uLightPos - vEyePos);
  vec3 V = normalize(-vEyePos);
  vec3 R = reflect(-L, N);
  float nl = max(dot(N, L), 0.0);
  float spec = nl > 0.0 ? pow(max(dot(R, V), 0.0), uShininess) : 0.0;
  gl_FragColor = vec4(kAmbient + uKd * nl + uKs * spec, 1.0);
}
