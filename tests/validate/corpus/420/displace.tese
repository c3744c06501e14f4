#version 420 core
layout(triangles, equal_spacing, cw) in;
layout(binding = 2) uniform sampler2D uDisplacement;
in vec2 tcUv[];
out vec2 teUv;
uniform mat4 uMvp;
uniform float uAmount;

void main() {
  teUv = gl_TessCoord.x * tcUv[0] + gl_TessCoord.y * tcUv[1] + gl_TessCoord.z * tcUv[2];
  vec4 p = gl_TessCoord.x * gl_in[0].gl_Position + gl_TessCoord.y * gl_in[1].gl_Position +
           gl_TessCoord.z * gl_in[2].gl_Position;
  p.y += texture(uDisplacement, teUv).r * uAmount;
  gl_Position = uMvp * p;
}
