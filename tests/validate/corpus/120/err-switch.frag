#version 120
uniform int mode;

void main() {
  vec3 c;
  switch (mode) {
    case 0: c = vec3(1.0, 0.0, 0.0); break;
    default: c = vec3(1.0);
  }
  gl_FragColor = vec4(c, 1.0);
}
