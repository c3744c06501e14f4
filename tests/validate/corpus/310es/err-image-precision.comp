#version 310 es
layout(local_size_x = 8) in;
layout(rgba8, binding = 0) writeonly uniform image2D uOut;

void main() {
  imageStore(uOut, ivec2(gl_GlobalInvocationID.xy), vec4(1.0));
}
