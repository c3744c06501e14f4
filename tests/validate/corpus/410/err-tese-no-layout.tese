#version 410 core
void main() {
  gl_Position = gl_in[0].gl_Position * gl_TessCoord.x;
}
