#version 110
uniform vec3 tint;

void main() {
  float alpha = 1;
  gl_FragColor = vec4(tint, alpha);
}
