#version 440
layout(location = 0) in vec3 aPosition;
layout(location = 1, component = 0) in vec2 aUv;
layout(location = 1, component = 2) in vec2 aLightmapUv;
layout(std140, binding = 0, align = 16) uniform Frame {
  layout(offset = 0) mat4 viewProjection;
  layout(offset = 64) vec4 time;
};
layout(xfb_buffer = 0, xfb_offset = 0) out vec2 vUv;

void main() {
  vUv = aUv + aLightmapUv * time.x;
  gl_Position = viewProjection * vec4(aPosition, 1.0);
}
