#version 440 core
layout(local_size_x = 64) in;

struct Command {
  uint count;
  uint instanceCount;
  uint first;
  uint baseInstance;
};

layout(std430, binding = 0) readonly buffer Bounds { vec4 spheres[]; };
layout(std430, binding = 1) writeonly buffer Commands { Command commands[]; };
layout(std140, binding = 0) uniform Frustum { vec4 planes[6]; };

bool visible(vec4 s) {
  for (int i = 0; i < 6; ++i) {
    if (dot(planes[i].xyz, s.xyz) + planes[i].w < -s.w) return false;
  }
  return true;
}

void main() {
  uint i = gl_GlobalInvocationID.x;
  commands[i].instanceCount = visible(spheres[i]) ? 1u : 0u;
}
