#version 330 core
// Sheet 1, task "phong" -- KNOWN MISTAKE "ambient-without-kd": ambient light not multiplied by the diffuse colour.
// Not a solution: the reference with one deliberate misconception, rendered
// to recognise it in student submissions. Derived from the "phong" model solution, fragment shader.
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

void main() {
    vec3 P = vWorldPos;
    // Interpolating unit vectors shortens them: renormalise.
    vec3 N = normalize(vWorldNormal);

    vec3 L = normalize(uLightPos - P);   // towards the light
    vec3 V = normalize(uCameraPos - P);  // towards the eye
    vec3 R = reflect(-L, N);             // mirror direction of the light

    vec3 kd = uKd;
    float NdotL = dot(N, L);
    vec3 diffuse = kd * max(NdotL, 0.0);
    // No highlight on surfaces that face away from the light.
    vec3 specular = NdotL > 0.0 ? uKs * pow(max(dot(R, V), 0.0), uShininess) : vec3(0.0);

    vec3 color = uAmbient + uLightColor * (diffuse + specular);  // MISTAKE: ambient not times kd
    fragColor = vec4(color, 1.0);  // linear, not gamma-encoded
}
