#version 450 es
void main() {
  gl_Position = vec4(0.0);
}
