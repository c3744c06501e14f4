#version 120
varying vec3 vNormal;
uniform vec3 uLight;

void main() {
  float d = max(dot(normalize(vNormal), normalize(uLightDir)), 0.0);
  gl_FragColor = vec4(vec3(d), 1.0);
}
