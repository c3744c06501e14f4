#version 400 core
layout(quads, fractional_odd_spacing, ccw) in;
in vec2 tcGrid[];
uniform sampler2D uHeight;
uniform mat4 uViewProjection;
out float teHeight;

void main() {
  vec2 uv = mix(mix(tcGrid[0], tcGrid[1], gl_TessCoord.x),
                mix(tcGrid[3], tcGrid[2], gl_TessCoord.x), gl_TessCoord.y);
  float h = texture(uHeight, uv).r;
  teHeight = h;
  gl_Position = uViewProjection * vec4(uv.x, h, uv.y, 1.0);
}
