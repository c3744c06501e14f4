#version 130
uniform Material {
  vec3 kd;
};
out vec4 color;

void main() {
  color = vec4(kd, 1.0);
}
