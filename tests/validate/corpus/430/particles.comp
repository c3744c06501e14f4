#version 430 core
layout(local_size_x = 128) in;

struct Particle {
  vec4 position;
  vec4 velocity;
};

layout(std430, binding = 0) buffer Particles {
  Particle particles[];
};

uniform float uDeltaTime;
uniform vec3 uGravity;

void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i >= uint(particles.length())) return;
  Particle p = particles[i];
  p.velocity.xyz += uGravity * uDeltaTime;
  p.position.xyz += p.velocity.xyz * uDeltaTime;
  if (p.position.y < 0.0) {
    p.position.y = -p.position.y;
    p.velocity.y = -0.6 * p.velocity.y;
  }
  particles[i] = p;
}
