#version 430 core
layout(location = 0) in flat int vDrawId;
layout(std430, binding = 4) readonly buffer Colors {
  vec4 colors[];
};
layout(location = 0) out vec4 fragColor;

void main() {
  fragColor = colors[vDrawId];
}
