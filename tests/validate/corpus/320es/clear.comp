#version 320 es
layout(local_size_x = 64) in;
layout(std430, binding = 0) writeonly buffer Counters {
  uint counters[];
};

void main() {
  counters[gl_GlobalInvocationID.x] = 0u;
}
