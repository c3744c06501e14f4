#version 450
layout(triangles) in;

void Main() {
  gl_Position = gl_in[0].gl_Position;
}
