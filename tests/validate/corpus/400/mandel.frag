#version 400
uniform dvec2 uCenter;
uniform double uScale;
uniform int uIterations;
in vec2 vUv;
out vec4 color;

vec3 fire(float t) { return vec3(t, t * t, t * t * t); }

void main() {
  dvec2 c = uCenter + dvec2(vUv - 0.5) * uScale;
  dvec2 z = dvec2(0.0);
  int i = 0;
  for (; i < uIterations && dot(z, z) < 4.0; ++i) {
    z = dvec2(z.x * z.x - z.y * z.y, 2.0 * z.x * z.y) + c;
  }
  color = vec4(fire(float(i) / float(uIterations)), 1.0);
}
