#version 420
void main() {
  gl_Position = vec4(gl_FragCoord.xy, 0.0, 1.0);
}
