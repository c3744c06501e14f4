#version 460
layout(local_size_x = 64, local_size_y = 1, local_size_z = 1) in;
layout(std430, binding = 0) buffer Data { uint data[]; };
layout(std430, binding = 1) buffer Flags { uint flags[]; };

void main() {
  uint i = gl_GlobalInvocationID.x;
  uint v = data[i];
  flags[i] = bitCount(v) > 4 ? 1u : 0u;
  atomicAdd(flags[0], 0u);
  memoryBarrierBuffer();
  data[i] = bitfieldReverse(v);
}
