#version 460
layout(location = 0) out vec4 fragColor;

void main() {
  fragColor = vec4(float(gl_DrawID));
}
