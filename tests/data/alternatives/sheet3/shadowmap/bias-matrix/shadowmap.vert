#version 330 core
// Sheet 3, task "shadowmap" -- correct alternative "bias-matrix".
// The remap from [-1, 1] to [0, 1] as the classic bias matrix multiplied onto
// the light's view-projection: B * c = (0.5 c.xyz + 0.5 c.w, c.w), so after
// the divide by w the point is c.xyz / c.w * 0.5 + 0.5, as the contract says.
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;

uniform mat4 uModel;
uniform mat4 uViewProjection;
uniform mat3 uNormalMatrix;
uniform mat4 uLightViewProjection;

out vec3 vWorld;
out vec3 vNormal;
out vec4 vShadowCoord;

// Column by column: a scale by 0.5, then a translation by 0.5 (times w).
const mat4 kBias = mat4(0.5, 0.0, 0.0, 0.0,
                        0.0, 0.5, 0.0, 0.0,
                        0.0, 0.0, 0.5, 0.0,
                        0.5, 0.5, 0.5, 1.0);

void main() {
    vec4 world = uModel * vec4(aPosition, 1.0);
    vWorld = world.xyz;
    vNormal = uNormalMatrix * aNormal;
    vShadowCoord = kBias * uLightViewProjection * world;
    gl_Position = uViewProjection * world;
}
