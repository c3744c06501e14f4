#version 120
attribute vec3 aPosition;
varying vec3 vN;
void main() { gl_Position = vec4(aPosition, 1.0) }
