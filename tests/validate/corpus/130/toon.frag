#version 130
in vec3 vNormal;
uniform vec3 uLightDir;
uniform vec3 uColor;
uniform int uBands;
out vec4 fragColor;

void main() {
  float d = max(dot(normalize(vNormal), normalize(uLightDir)), 0.0);
  float band = floor(d * float(uBands)) / float(uBands);
  fragColor = vec4(uColor * (0.2 + 0.8 * band), 1.0);
}
