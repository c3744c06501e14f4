#version 430
layout(local_size_x = 16) in;
layout(std430, binding = 0) readonly buffer Input { uint values[]; };

void main() {
  values[gl_GlobalInvocationID.x] = 0u;
}
