#version 150 core
in vec3 aPosition;
in vec3 aNormal;
uniform mat4 uModel;
uniform mat4 uViewProjection;
out VertexData {
  vec3 normal;
  vec3 worldPos;
} vs_out;

void main() {
  vec4 world = uModel * vec4(aPosition, 1.0);
  vs_out.worldPos = world.xyz;
  vs_out.normal = mat3(uModel) * aNormal;
  gl_Position = uViewProjection * world;
}
