#version 330 core
// The environment of the envmap task, drawn into each face of a cube map
// around the origin: a sky over a checkered ground, a sun where the scene's
// light is, and coloured posts around the horizon, so that every direction
// looks different from its neighbours and from its mirror images.
in vec2 vFace;

uniform mat4 uInverseView;  // in this pass: the cube face's camera
uniform vec3 uLightPos;     // the sun's direction from the origin

layout(location = 0) out vec4 fragColor;

const float PI = 3.14159265358979;

vec3 environment(vec3 d) {
    vec3 sun = normalize(uLightPos);
    if (d.y < 0.0) {
        // Ground: a checker of 1 m squares on the plane 1.5 m below.
        vec2 p = d.xz * (1.5 / max(-d.y, 1e-3));
        float checker = mod(floor(p.x) + floor(p.y), 2.0);
        vec3 ground = mix(vec3(0.30, 0.22, 0.14), vec3(0.75, 0.72, 0.62), checker);
        return mix(ground, vec3(0.55, 0.60, 0.65), exp(-8.0 * -d.y));
    }
    vec3 sky = mix(vec3(0.85, 0.75, 0.60), vec3(0.15, 0.35, 0.80), pow(d.y, 0.5));
    // Eight posts around the horizon, each its own colour.
    float azimuth = atan(d.z, d.x) / (2.0 * PI) + 0.5;  // 0 to 1
    float post = floor(azimuth * 8.0);
    float inside = step(0.35, fract(azimuth * 8.0)) * step(fract(azimuth * 8.0), 0.65);
    vec3 hue = 0.5 + 0.45 * cos(2.0 * PI * (post / 8.0 + vec3(0.0, 0.33, 0.67)));
    sky = mix(sky, hue, inside * step(d.y, 0.35));
    // The sun and its glow.
    float c = max(dot(d, sun), 0.0);
    sky += vec3(1.0, 0.9, 0.7) * (step(0.995, c) + 0.35 * pow(c, 64.0));
    return min(sky, vec3(1.0));
}

void main() {
    // A face sees 90 degrees: its far plane spans -1 to 1 at distance 1.
    vec3 d = normalize(mat3(uInverseView) * vec3(vFace, -1.0));
    fragColor = vec4(environment(d), 1.0);
}
