#version 320 es
layout(points) in;
layout(points, max_vertices = 1) out;
out vec4 gColor;

void main() {
  gColor = vec4(gl_in[0].gl_Position.x);
  gl_Position = gl_in[0].gl_Position;
  EmitVertex();
}
