#version 420 core
layout(early_fragment_tests) in;
layout(binding = 0, r32ui) uniform coherent uimage2D uHeads;
layout(binding = 0, offset = 0) uniform atomic_uint uCounter;
layout(binding = 1, rgba32ui) uniform writeonly uimageBuffer uNodes;
in vec4 vColor;

void main() {
  uint node = atomicCounterIncrement(uCounter);
  uint previous = imageAtomicExchange(uHeads, ivec2(gl_FragCoord.xy), node);
  imageStore(uNodes, int(node),
             uvec4(packUnorm4x8(vColor), floatBitsToUint(gl_FragCoord.z), previous, 0u));
}
