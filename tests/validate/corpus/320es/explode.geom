#version 320 es
precision highp float;
layout(triangles) in;
layout(triangle_strip, max_vertices = 3) out;
uniform float uTime;

void main() {
  vec3 a = gl_in[0].gl_Position.xyz;
  vec3 b = gl_in[1].gl_Position.xyz;
  vec3 c = gl_in[2].gl_Position.xyz;
  vec3 n = normalize(cross(b - a, c - a));
  for (int i = 0; i < 3; ++i) {
    gl_Position = gl_in[i].gl_Position + vec4(n * uTime, 0.0);
    EmitVertex();
  }
  EndPrimitive();
}
