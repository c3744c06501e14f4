#version 330 core
// The shadow pass: the scene's mesh seen from the light. In a pass the
// derived matrices are the pass camera's, so uViewProjection is the light's
// here.
layout(location = 0) in vec3 aPosition;

uniform mat4 uModel;
uniform mat4 uViewProjection;

void main() {
    gl_Position = uViewProjection * uModel * vec4(aPosition, 1.0);
}
