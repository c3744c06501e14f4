#version 310 es
layout(local_size_x = 8, local_size_y = 8);
layout(std430, binding = 0) buffer Data { float data[]; };

void main() {
  data[gl_GlobalInvocationID.x] *= 2.0;
}
