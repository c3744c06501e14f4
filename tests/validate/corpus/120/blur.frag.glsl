#version 120
uniform sampler2D image;
uniform vec2 texel;
varying vec2 uv;

const float weights[5] = float[5](0.227, 0.195, 0.122, 0.054, 0.016);

void main() {
  vec3 sum = texture2D(image, uv).rgb * weights[0];
  for (int i = 1; i < 5; ++i) {
    vec2 offset = texel * float(i);
    sum += texture2D(image, uv + offset).rgb * weights[i];
    sum += texture2D(image, uv - offset).rgb * weights[i];
  }
  gl_FragColor = vec4(sum, 1.0);
}
