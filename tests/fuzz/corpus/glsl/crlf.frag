#version 330 core
// Saved on Windows: CRLF line endings.
layout(location = 0) out vec4 fragColor;

void main() {
  fragColor = vec4(missingColor, 1.0);
}
