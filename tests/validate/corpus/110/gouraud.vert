#version 110
// Per-vertex diffuse lighting with the fixed-function matrices.
uniform vec3 lightDir;
varying vec4 shade;

void main() {
  vec3 n = normalize(gl_NormalMatrix * gl_Normal);
  float diffuse = max(dot(n, normalize(lightDir)), 0.0);
  shade = gl_Color * (0.1 + 0.9 * diffuse);
  gl_Position = gl_ModelViewProjectionMatrix * gl_Vertex;
}
