#version 430
layout(local_size_x = 32) in;
layout(std430, binding = 0) buffer Data { float data[]; };

void main() {
  data[gl_GlobalInvocationID.x] = vec2(1.0);
}
