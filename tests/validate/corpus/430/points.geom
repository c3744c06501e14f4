#version 430
layout(points) in;
layout(points, max_vertices = 1) out;
layout(location = 0) in vec4 vColor[];
layout(location = 0) out vec4 gColor;

void main() {
  if (vColor[0].a > 0.0) {
    gColor = vColor[0];
    gl_Position = gl_in[0].gl_Position;
    gl_PointSize = 4.0;
    EmitVertex();
  }
}
