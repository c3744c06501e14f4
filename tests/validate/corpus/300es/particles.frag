#version 300 es
precision mediump float;
in vec4 vColor;
layout(location = 0) out vec4 outColor;

void main() {
  vec2 c = gl_PointCoord * 2.0 - 1.0;
  float r2 = dot(c, c);
  if (r2 > 1.0) discard;
  outColor = vec4(vColor.rgb, vColor.a * (1.0 - r2));
}
