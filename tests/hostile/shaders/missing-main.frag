#version 330 core
// Sheet 1, task "phong" -- model solution, fragment shader.
// The lighting model of the sheet, evaluated per fragment in world space.

in vec3 vWorldPos;
in vec3 vWorldNormal;

uniform vec3 uCameraPos;  // world space
uniform vec3 uLightPos;   // world space
uniform vec3 uLightColor;
uniform vec3 uAmbient;
uniform vec3 uKd;
uniform vec3 uKs;
uniform float uShininess;

layout(location = 0) out vec4 fragColor;

