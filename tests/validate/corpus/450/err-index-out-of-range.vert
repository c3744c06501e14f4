#version 450
layout(location = 0) in vec3 aPosition;
const vec3 kOffsets[2] = vec3[](vec3(0.0), vec3(1.0));

void main() {
  gl_Position = vec4(aPosition + kOffsets[2], 1.0);
}
