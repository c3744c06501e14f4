#version 150 compatibility
uniform sampler2DMS samples;
uniform int sampleCount;

void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  vec4 sum = vec4(0.0);
  for (int s = 0; s < sampleCount; ++s) sum += texelFetch(samples, p, s);
  gl_FragColor = sum / float(sampleCount);
}
