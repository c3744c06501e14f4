#version 330 core
// Sheet 3, task "envmap" -- correct alternative "fragment-transform".
// Passes the object-space position and normal on; the fragment shader takes
// them to world space. Both transforms are linear (affine), so transforming
// the interpolated values equals interpolating the transformed ones.
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;

uniform mat4 uModel;
uniform mat4 uViewProjection;

out vec3 vObject;
out vec3 vObjectNormal;

void main() {
    vObject = aPosition;
    vObjectNormal = aNormal;
    gl_Position = uViewProjection * (uModel * vec4(aPosition, 1.0));
}
