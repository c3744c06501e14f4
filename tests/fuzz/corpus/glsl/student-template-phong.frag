#version 330 core
// Sheet 1, task "phong": per-fragment lighting (Phong shading), fragment shader.
// Evaluate the sheet's lighting model for every fragment, in world space.
// As handed out, it writes the flat colour uKd.

// TODO 1: declare the inputs matching the two outputs of phong.vert.

uniform vec3 uCameraPos;     // eye position, world space
uniform vec3 uLightPos;      // point light position, world space
uniform vec3 uLightColor;    // linear RGB
uniform vec3 uAmbient;       // linear RGB ambient light
uniform vec3 uKd;            // diffuse reflectance
uniform vec3 uKs;            // specular reflectance
uniform float uShininess;    // Phong exponent

layout(location = 0) out vec4 fragColor;

void main() {
    // TODO 2: P, the interpolated world-space position, and N, the
    //         interpolated world-space normal normalised again (interpolation
    //         shortens unit vectors).
    // TODO 3: the unit vectors L (from P towards uLightPos) and V (from P
    //         towards uCameraPos), and R, the reflection of -L about N
    //         (GLSL's reflect()).
    // TODO 4: with kd = uKd, as in the contract:
    //           diffuse  = kd * max(N.L, 0)
    //           specular = uKs * max(R.V, 0)^uShininess where N.L > 0, else 0
    //           color    = uAmbient * kd + uLightColor * (diffuse + specular)
    //         No attenuation, no Blinn half vector.
    // TODO 5: write vec4(color, 1.0) instead of the flat uKd; no gamma
    //         encoding in this task.
    fragColor = vec4(uKd, 1.0);
}
