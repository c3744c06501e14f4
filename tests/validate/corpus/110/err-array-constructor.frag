#version 110
void main() {
  float w[3] = float[3](0.25, 0.5, 0.25);
  gl_FragColor = vec4(w[0] + w[1] + w[2]);
}
