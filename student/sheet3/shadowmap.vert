#version 330 core
// Sheet 3, task "shadowmap": vertex shader.
// Pass the world-space position and normal to the fragment shader, and the
// position in the light's clip space. As handed out, it only places the
// vertex on the screen.

layout(location = 0) in vec3 aPosition;  // object space
layout(location = 1) in vec3 aNormal;    // object space, unit length

uniform mat4 uModel;                // object -> world
uniform mat4 uViewProjection;       // world -> clip
uniform mat3 uNormalMatrix;         // transpose(inverse(mat3(uModel)))
uniform mat4 uLightViewProjection;  // world -> the light's clip space

// TODO 1: declare outputs for the world-space position and normal, and for
//         the position in the light's clip space
//         (uLightViewProjection * world position), and write them in main().

void main() {
    gl_Position = uViewProjection * uModel * vec4(aPosition, 1.0);
}
