#version 420 core
layout(binding = 0) uniform readonly image2D uSource;
out vec4 color;

void main() {
  color = imageLoad(uSource, ivec2(gl_FragCoord.xy));
}
