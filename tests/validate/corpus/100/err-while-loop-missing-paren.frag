#version 100
precision mediump float;
uniform int uCount;

void main() {
  float sum = 0.0;
  int i = 0;
  while (i < uCount {
    sum += 0.1;
    i++;
  }
  gl_FragColor = vec4(sum);
}
