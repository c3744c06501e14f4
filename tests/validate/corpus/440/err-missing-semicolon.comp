#version 440
layout(local_size_x = 8, local_size_y = 8) in;
layout(binding = 0, r32f) uniform image2D uField;

void main() {
  ivec2 p = ivec2(gl_GlobalInvocationID.xy)
  imageStore(uField, p, vec4(0.0));
}
