#version 460
layout(local_size_x = 64) in;
layout(std430, binding = 0) buffer Data { uint data[]; };

void main() {
  data[gl_GlobalInvocationId.x] = 1u;
}
