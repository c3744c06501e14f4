#version 430
layout(local_size_x = 32) in;
shared float tile[32];

void main() {
  if (gl_LocalInvocationID.x == 0u) {
    tile[0] = 1.0;
  }
  barrier()
}
