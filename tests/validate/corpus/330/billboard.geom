#version 330 core
layout(points) in;
layout(triangle_strip, max_vertices = 4) out;
uniform mat4 uProjection;
uniform float uSize;
out vec2 gUv;

void main() {
  vec4 center = gl_in[0].gl_Position;
  for (int i = 0; i < 4; ++i) {
    vec2 corner = vec2(i % 2, i / 2);
    gUv = corner;
    gl_Position = uProjection * (center + vec4((corner - 0.5) * uSize, 0.0, 0.0));
    EmitVertex();
  }
  EndPrimitive();
}
