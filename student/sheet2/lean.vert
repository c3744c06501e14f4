#version 330 core
// Sheet 2, task "lean": vertex shader.
// Pass the world-space position and normal and the texture coordinates to
// the fragment shader, as in Sheet 1's "normalmap". As handed out, it only
// places the vertex on the screen.

layout(location = 0) in vec3 aPosition;  // object space
layout(location = 1) in vec3 aNormal;    // object space, unit length
layout(location = 2) in vec2 aTexCoord;

uniform mat4 uModel;         // object -> world
uniform mat4 uView;          // world -> eye
uniform mat4 uProjection;    // eye -> clip
uniform mat3 uNormalMatrix;  // transpose(inverse(mat3(uModel)))

// TODO 1: declare three outputs: the world-space position, the world-space
//         normal (uNormalMatrix * aNormal) and the texture coordinates, and
//         write them in main().

void main() {
    gl_Position = uProjection * uView * uModel * vec4(aPosition, 1.0);
}
