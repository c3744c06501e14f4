#version 400
in float teHeight;
uniform vec3 uLow;
uniform vec3 uHigh;
out vec4 fragColor;

void main() {
  fragColor = vec4(mix(uLow, uHigh, smoothstep(0.2, 0.8, teHeight)), 1.0);
}
