#version 320 es
void main() {
  gl_Position = gl_in[0].gl_Position;
}
