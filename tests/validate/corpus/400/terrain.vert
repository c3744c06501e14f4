#version 400 core
layout(location = 0) in vec2 aGrid;
out vec2 vGrid;

void main() {
  vGrid = aGrid;
  gl_Position = vec4(aGrid.x, 0.0, aGrid.y, 1.0);
}
