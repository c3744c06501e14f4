#version 450
layout(local_size_x = 256) in;
layout(std430, binding = 0) readonly buffer Input { float values[]; };
layout(std430, binding = 1) buffer Output { float sums[]; };
shared float partial[256];

void main() {
  uint l = gl_LocalInvocationIndex;
  partial[l] = values[gl_GlobalInvocationID.x];
  barrier();
  for (uint stride = 128u; stride > 0u; stride >>= 1u) {
    if (l < stride) partial[l] += partial[l + stride];
    barrier();
  }
  if (l == 0u) sums[gl_WorkGroupID.x] = partial[0];
}
