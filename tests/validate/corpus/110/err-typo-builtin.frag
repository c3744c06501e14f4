#version 110
varying vec3 normal;

void main() {
  vec3 n = normalise(normal);
  gl_FragColor = vec4(n * 0.5 + 0.5, 1.0);
}
