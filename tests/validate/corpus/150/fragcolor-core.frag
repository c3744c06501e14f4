#version 150 core
void main() {
  gl_FragColor = vec4(1.0);
}
