#version 330 core
// The shadow pass: the scene from the light. uViewProjection is the pass
// camera's here.
layout(location = 0) in vec3 aPosition;
uniform mat4 uModel;
uniform mat4 uViewProjection;
void main() { gl_Position = uViewProjection * uModel * vec4(aPosition, 1.0); }
