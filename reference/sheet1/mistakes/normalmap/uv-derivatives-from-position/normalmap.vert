#version 330 core
// Sheet 1, task "normalmap" -- KNOWN MISTAKE "uv-derivatives-from-position": uv derivatives taken from the position.
// Not a solution: the reference with one deliberate misconception, rendered
// to recognise it in student submissions. Derived from the "normalmap" model solution, vertex shader.
// As in "phong", plus the texture coordinates. No tangents are needed: the
// fragment shader builds the tangent frame from screen-space derivatives.

layout(location = 0) in vec3 aPosition;  // object space
layout(location = 1) in vec3 aNormal;    // object space, unit length
layout(location = 2) in vec2 aTexCoord;

uniform mat4 uModel;         // object -> world
uniform mat4 uView;          // world -> eye
uniform mat4 uProjection;    // eye -> clip
uniform mat3 uNormalMatrix;  // transpose(inverse(mat3(uModel)))

out vec3 vWorldPos;     // surface point, world space
out vec3 vWorldNormal;  // interpolated geometric normal, world space
out vec2 vTexCoord;

void main() {
    vec4 worldPos = uModel * vec4(aPosition, 1.0);
    vWorldPos = worldPos.xyz;
    vWorldNormal = uNormalMatrix * aNormal;  // normalised per fragment
    vTexCoord = aTexCoord;
    gl_Position = uProjection * uView * worldPos;
}
