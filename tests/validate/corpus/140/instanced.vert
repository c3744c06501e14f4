#version 140
in vec3 position;
in vec3 normal;

uniform Camera {
  mat4 view;
  mat4 projection;
};
uniform samplerBuffer offsets;

out vec3 worldNormal;

void main() {
  vec3 offset = texelFetch(offsets, gl_InstanceID).xyz;
  worldNormal = normal;
  gl_Position = projection * view * vec4(position + offset, 1.0);
}
