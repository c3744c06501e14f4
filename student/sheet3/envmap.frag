#version 330 core
// Sheet 3, task "envmap": fragment shader.
// The environment reflected and refracted, mixed by Schlick's Fresnel. As
// handed out, it writes mid grey.

// TODO 2: declare the inputs matching the outputs of envmap.vert.

uniform vec3 uCameraPos;           // eye position, world space
uniform float uIor;                // the object's index of refraction
uniform samplerCube uEnvironment;  // the world around the origin

layout(location = 0) out vec4 fragColor;

void main() {
    // TODO 3: I = normalize(P - uCameraPos), N the renormalised normal;
    //         R = reflect(I, N), T = refract(I, N, 1 / uIor).
    // TODO 4: F0 = ((uIor - 1) / (uIor + 1))^2;
    //         F = F0 + (1 - F0) * (1 - max(dot(-I, N), 0))^5.
    // TODO 5: write mix(texture(uEnvironment, T).rgb,
    //                   texture(uEnvironment, R).rgb, F).
    fragColor = vec4(vec3(0.5), 1.0);
}
