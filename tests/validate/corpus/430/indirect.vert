#version 430 core
layout(location = 0) in vec3 aPosition;
layout(std430, binding = 3) readonly buffer Models {
  mat4 models[];
};
layout(location = 0) uniform mat4 uViewProjection;
layout(location = 0) out flat int vDrawId;

void main() {
  vDrawId = gl_InstanceID;
  gl_Position = uViewProjection * models[gl_InstanceID] * vec4(aPosition, 1.0);
}
