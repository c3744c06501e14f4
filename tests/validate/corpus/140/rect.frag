#version 140
uniform sampler2DRect frame;
uniform float exposure;
out vec4 color;

void main() {
  vec3 hdr = texture(frame, gl_FragCoord.xy).rgb;
  vec3 mapped = vec3(1.0) - exp(-hdr * exposure);
  color = vec4(pow(mapped, vec3(1.0 / 2.2)), 1.0);
}
