#version 310 es
layout(location = 0) in vec2 aCorner;
layout(std140, binding = 0) uniform Sprites {
  vec4 rects[64];
};
uniform mat4 uProjection;
out vec2 vUv;

void main() {
  vec4 r = rects[gl_InstanceID];
  vUv = aCorner;
  gl_Position = uProjection * vec4(r.xy + aCorner * r.zw, 0.0, 1.0);
}
