#version 150
uniform dvec3 center;
out vec4 color;

void main() {
  color = vec4(vec3(center), 1.0);
}
