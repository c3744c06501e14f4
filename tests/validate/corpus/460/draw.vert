#version 460 core
layout(location = 0) in vec3 aPosition;
layout(std430, binding = 0) readonly buffer Transforms { mat4 transforms[]; };
layout(location = 0) uniform mat4 uViewProjection;
layout(location = 0) out flat uint vDraw;

void main() {
  vDraw = uint(gl_DrawID + gl_BaseInstance);
  gl_Position = uViewProjection * transforms[gl_DrawID] * vec4(aPosition, 1.0);
}
