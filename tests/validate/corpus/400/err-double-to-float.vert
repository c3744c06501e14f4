#version 400
uniform dmat4 uMvp;
in dvec3 aPosition;

void main() {
  gl_Position = uMvp * dvec4(aPosition, 1.0);
}
