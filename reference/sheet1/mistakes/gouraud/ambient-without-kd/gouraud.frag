#version 330 core
// Sheet 1, task "gouraud" -- KNOWN MISTAKE "ambient-without-kd": ambient light not multiplied by the diffuse colour.
// Not a solution: the reference with one deliberate misconception, rendered
// to recognise it in student submissions. Derived from the "gouraud" model solution, fragment shader.
// All the lighting happened per vertex; here we only write the interpolated colour.

in vec3 vColor;

layout(location = 0) out vec4 fragColor;

void main() {
    fragColor = vec4(vColor, 1.0);  // linear, not gamma-encoded
}
