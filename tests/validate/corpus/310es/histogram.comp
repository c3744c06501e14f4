#version 310 es
layout(local_size_x = 16, local_size_y = 16) in;
layout(rgba8, binding = 0) readonly uniform highp image2D uImage;
layout(std430, binding = 1) buffer Histogram {
  uint bins[256];
};

void main() {
  ivec2 p = ivec2(gl_GlobalInvocationID.xy);
  if (any(greaterThanEqual(p, imageSize(uImage)))) return;
  vec3 c = imageLoad(uImage, p).rgb;
  float luma = dot(c, vec3(0.2126, 0.7152, 0.0722));
  atomicAdd(bins[uint(luma * 255.0)], 1u);
}
