#version 140
struct Light {
  vec3 position;
  vec3 color;
};
uniform Light light;
in vec3 position;
out vec3 tint;

void main() {
  tint = light.colour;
  gl_Position = vec4(position - light.position, 1.0);
}
