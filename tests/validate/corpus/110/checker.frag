#version 110
uniform float scale;
varying vec2 uv;

float checker(vec2 p) {
  vec2 cell = floor(p * scale);
  return mod(cell.x + cell.y, 2.0);
}

void main() {
  float c = checker(uv);
  vec3 dark = vec3(0.2, 0.2, 0.25);
  vec3 light = vec3(0.9, 0.9, 0.85);
  gl_FragColor = vec4(mix(dark, light, c), 1.0);
}
