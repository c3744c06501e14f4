#version 150
in VertexData {
  vec3 normal;
  vec3 worldPos;
} fs_in;
uniform vec3 uLightPos;
out vec4 fragColor;

void main() {
  vec3 L = normalize(uLightPos - fs_in.worldPos);
  float d = max(dot(normalize(fs_in.normal), L), 0.0);
  fragColor = vec4(vec3(0.1 + d), 1.0);
}
