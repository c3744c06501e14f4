#version 330 core
// Sheet 1, task "gouraud" -- KNOWN MISTAKE "ambient-without-kd": ambient light not multiplied by the diffuse colour.
// Not a solution: the reference with one deliberate misconception, rendered
// to recognise it in student submissions. Derived from the "gouraud" model solution, vertex shader.
// Gouraud shading: the lighting model is evaluated once per vertex, in world
// space, and the resulting colour is interpolated across the triangle.

layout(location = 0) in vec3 aPosition;  // object space
layout(location = 1) in vec3 aNormal;    // object space, unit length

uniform mat4 uModel;         // object -> world
uniform mat4 uView;          // world -> eye
uniform mat4 uProjection;    // eye -> clip
uniform mat3 uNormalMatrix;  // transpose(inverse(mat3(uModel)))

uniform vec3 uCameraPos;     // world space
uniform vec3 uLightPos;      // world space
uniform vec3 uLightColor;
uniform vec3 uAmbient;
uniform vec3 uKd;
uniform vec3 uKs;
uniform float uShininess;

out vec3 vColor;  // lit colour, interpolated by the rasteriser

void main() {
    vec4 worldPos = uModel * vec4(aPosition, 1.0);
    gl_Position = uProjection * uView * worldPos;

    // Surface point and unit normal in world space. Normals transform with
    // the normal matrix, which stays correct under non-uniform scaling.
    vec3 P = worldPos.xyz;
    vec3 N = normalize(uNormalMatrix * aNormal);

    vec3 L = normalize(uLightPos - P);   // towards the light
    vec3 V = normalize(uCameraPos - P);  // towards the eye
    vec3 R = reflect(-L, N);             // mirror direction of the light

    vec3 kd = uKd;
    float NdotL = dot(N, L);
    vec3 diffuse = kd * max(NdotL, 0.0);
    // No highlight on surfaces that face away from the light.
    vec3 specular = NdotL > 0.0 ? uKs * pow(max(dot(R, V), 0.0), uShininess) : vec3(0.0);

    vColor = uAmbient + uLightColor * (diffuse + specular);  // MISTAKE: ambient not times kd
}
