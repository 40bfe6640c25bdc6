// Per-particle time-integration updates; the solver decides the order of the stages and the backend
// runs each stage over its particles. XML keys: StepAlgorithm, VerletSteps.
//
// Symplectic position-Verlet (Leimkuhler, Reich & Skeel 1996; Monaghan 2005, Rep. Prog. Phys. 68:1703):
//   predictor:  rho^{n+1/2} = rho^n + dt/2 drho^n,   u^{n+1/2} = u^n + dt/2 (a^n + g),   x^{n+1/2} = x^n + dt/2 u^n
//   corrector:  u^{n+1} = u^n + dt (a^{n+1/2} + g),  x^{n+1} = x^n + dt/2 (u^n + u^{n+1}),
//               rho^{n+1} = rho^n (2 - eps)/(2 + eps),  eps = -(drho^{n+1/2}/rho^{n+1/2}) dt
//               (the exact solution of d rho/dt = rho * const over the step, to second order).
// Verlet (Verlet 1967) with an Euler step every VerletSteps steps to decouple the two leap-frog chains:
//   rho^{n+1} = rho^{n-1} + 2 dt drho^n,  u^{n+1} = u^{n-1} + 2 dt (a^n + g),
//   x^{n+1} = x^n + dt u^n + dt^2/2 (a^n + g);  Euler: n-1 -> n and 2 dt -> dt.
// Dynamic boundary particles (Crespo et al. 2007): only their density is integrated, clamped below at
// rho0 so that walls never suck fluid in.
#pragma once
#include "shoal/core/vec.hpp"

namespace shoal::integrate {

SHOAL_HD inline real symplectic_density(real rho_n, real rho_half, real drho_half, real dt) {
  const real eps = -drho_half / rho_half * dt;
  return rho_n * (real(2) - eps) / (real(2) + eps);
}

SHOAL_HD inline real clamp_wall_density(real rho, real rho0) { return rho < rho0 ? rho0 : rho; }

struct FluidState {
  Vec3d pos;
  Vec3f vel;
  real rho;
};

SHOAL_HD inline FluidState symplectic_predictor(const FluidState& s, const Vec3f& ace, real drho, const Vec3f& gravity,
                                                real dt) {
  const real half = real(0.5) * dt;
  FluidState out;
  out.rho = s.rho + half * drho;
  out.vel = s.vel + (ace + gravity) * half;
  out.pos = s.pos + Vec3d(s.vel) * double(half);
  return out;
}

// s0 is the state at t^n; ace/drho/rho_half come from the interaction at t^{n+1/2}.
SHOAL_HD inline FluidState symplectic_corrector(const FluidState& s0, const Vec3f& ace, real drho, real rho_half,
                                                const Vec3f& gravity, real dt) {
  FluidState out;
  out.vel = s0.vel + (ace + gravity) * dt;
  out.pos = s0.pos + Vec3d(s0.vel + out.vel) * (0.5 * double(dt));
  out.rho = symplectic_density(s0.rho, rho_half, drho, dt);
  return out;
}

// prev is the state at t^{n-1} (only vel and rho are used), cur at t^n. euler: the every-VerletSteps step.
SHOAL_HD inline FluidState verlet(const FluidState& prev, const FluidState& cur, const Vec3f& ace, real drho,
                                  const Vec3f& gravity, real dt, bool euler) {
  const Vec3f acc = ace + gravity;
  FluidState out;
  if (euler) {
    out.rho = cur.rho + dt * drho;
    out.vel = cur.vel + acc * dt;
  } else {
    out.rho = prev.rho + real(2) * dt * drho;
    out.vel = prev.vel + acc * (real(2) * dt);
  }
  out.pos = cur.pos + Vec3d(cur.vel * dt + acc * (real(0.5) * dt * dt));
  return out;
}

}  // namespace shoal::integrate
