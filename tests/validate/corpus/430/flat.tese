#version 430
layout(triangles) in;
layout(location = 0) in vec3 tcNormal[];
layout(location = 0) out vec3 teNormal;

void main() {
  teNormal = normalize(tcNormal[0] + tcNormal[1] + tcNormal[2]);
  gl_Position = gl_TessCoord.x * gl_in[0].gl_Position + gl_TessCoord.y * gl_in[1].gl_Position +
                gl_TessCoord.z * gl_in[2].gl_Position;
}
