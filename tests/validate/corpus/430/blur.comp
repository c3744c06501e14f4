#version 430
layout(local_size_x = 256) in;
layout(binding = 0, rgba16f) uniform readonly image2D uInput;
layout(binding = 1, rgba16f) uniform writeonly image2D uOutput;
shared vec4 row[256 + 8];

void main() {
  ivec2 p = ivec2(gl_GlobalInvocationID.xy);
  uint l = gl_LocalInvocationID.x;
  row[l + 4] = imageLoad(uInput, p);
  if (l < 4) {
    row[l] = imageLoad(uInput, p - ivec2(4, 0));
    row[l + 260] = imageLoad(uInput, p + ivec2(256, 0));
  }
  memoryBarrierShared();
  barrier();
  vec4 sum = vec4(0.0);
  for (int k = 0; k <= 8; ++k) sum += row[l + k];
  imageStore(uOutput, p, sum / 9.0);
}
