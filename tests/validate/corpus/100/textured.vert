#version 100
// Textured quad for a 2D sprite batch.
attribute vec2 aPosition;
attribute vec2 aTexCoord;
uniform mat4 uProjection;
varying vec2 vTexCoord;

void main() {
  vTexCoord = aTexCoord;
  gl_Position = uProjection * vec4(aPosition, 0.0, 1.0);
}
