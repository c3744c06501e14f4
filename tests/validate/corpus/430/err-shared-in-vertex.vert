#version 430
shared vec4 cache[8];

void main() {
  gl_Position = cache[0];
}
