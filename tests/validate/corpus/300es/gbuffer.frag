#version 300 es
precision highp float;
precision highp int;
in vec3 vNormal;
in vec2 vUv;
uniform sampler2D uAlbedo;
uniform uint uMaterialId;
layout(location = 0) out vec4 gAlbedo;
layout(location = 1) out vec4 gNormal;
layout(location = 2) out uint gMaterial;

void main() {
  gAlbedo = texture(uAlbedo, vUv);
  gNormal = vec4(normalize(vNormal) * 0.5 + 0.5, 1.0);
  gMaterial = uMaterialId;
}
