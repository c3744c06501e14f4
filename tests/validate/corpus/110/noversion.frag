/* No #version directive at all; the compiler assumes 1.10. */
uniform vec3 color;

void main() {
  gl_FragColor = vec4(color, 1.0);
}
