#version 100
#ifdef GL_FRAGMENT_PRECISION_HIGH
precision highp float;
#else
precision mediump float;
#endif

uniform sampler2D uScene;
uniform vec2 uResolution;
uniform float uStrength;
varying vec2 vUv;

float vignette(vec2 uv) {
  vec2 d = uv - vec2(0.5);
  return 1.0 - uStrength * dot(d, d) * 2.0;
}

void main() {
  vec3 color = texture2D(uScene, vUv).rgb;
  color *= clamp(vignette(vUv), 0.0, 1.0);
  gl_FragColor = vec4(color, 1.0);
}
