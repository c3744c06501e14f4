#version 450
layout(triangles, fractional_even_spacing, ccw) in;
layout(location = 0) in vec3 tcNormal[];
layout(location = 1) patch in vec3 pCenter;
layout(location = 0) out vec3 teNormal;
layout(location = 0) uniform mat4 uMvp;

void main() {
  vec3 b = gl_TessCoord;
  vec3 p = b.x * gl_in[0].gl_Position.xyz + b.y * gl_in[1].gl_Position.xyz +
           b.z * gl_in[2].gl_Position.xyz;
  teNormal = normalize(b.x * tcNormal[0] + b.y * tcNormal[1] + b.z * tcNormal[2]);
  p += (p - pCenter) * 0.1;
  gl_Position = uMvp * vec4(p, 1.0);
}
