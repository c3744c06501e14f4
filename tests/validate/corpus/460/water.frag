#version 460 core
layout(location = 0) in float teWave;
layout(location = 0) out vec4 fragColor;

void main() {
  vec3 deep = vec3(0.0, 0.1, 0.3);
  vec3 foam = vec3(0.8, 0.9, 1.0);
  fragColor = vec4(mix(deep, foam, smoothstep(0.6, 1.0, teWave)), 1.0);
}
