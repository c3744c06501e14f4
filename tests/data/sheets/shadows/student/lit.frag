#version 330 core
layout(location = 0) out vec4 fragColor;
void main() {
  // TODO 2: light the fragment, darkened where the shadow map says it is hidden.
  fragColor = vec4(0.0, 0.0, 0.0, 1.0);
}
