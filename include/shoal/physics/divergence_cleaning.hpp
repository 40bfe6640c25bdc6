// Divergence cleaning, hyperbolic/parabolic (Fourtakas et al. 2025, Comput. Fluids; after Dedner et al.
// 2002 and Tricco & Price 2012 for MHD). XML key: DivCleanKp (kappa; 0 = off). Symplectic only.
//
// A scalar psi per fluid particle (units m^2/s^2, initially 0) is coupled to the velocity:
//   d psi_a/dt = -c0^2 (div u)_a - psi_a / tau_a,     1/tau_a = c_a / h,   c_a = kappa sqrt(max(P_a, 0)/rho_a)
//   d u_a/dt  += -(grad psi)_a
// Option DivCleanSigma = sigma > 0: c_a = max(kappa sqrt(max(P_a, 0)/rho_a), sigma c0), a floor at Tricco & Price's
// global rate sigma c0/h (the seed quotes it, sigma <= 0.3 "or physics might be filtered out"); DualSPHysics' GPU
// code uses sigma = 1. Where P ~ 0 (a patch after impact, no gravity) the local rate alone barely damps psi.
// Taking the divergence of the momentum equation gives a damped wave equation for div u: compressions
// travel away at c0 and decay at rate c_a/h, instead of ringing through the fluid as acoustic waves.
//
// Discretisation (derived here; docs/formulation.md has the steps):
//   (div u)_a     = -sum_b V_b u_ab . grad_a W_ab          (the continuity sum, so the psi equation costs no
//                                                           extra neighbour work)
//   -(grad psi)_a = -sum_b m_b (psi_a / rho_b + psi_b / rho_a) grad_a W_ab
// The gradient is the one whose pair term is the negative adjoint of that divergence: the pair force is
// antisymmetric (linear momentum is conserved exactly), and the coupling conserves
//   E = sum_a m_a |u_a|^2 / 2 + sum_a m_a psi_a^2 / (2 c0^2)
// term by term, so cleaning can only remove energy, through -psi/tau. For rho_a = rho_b it is the
// sum form -sum_b (psi_a + psi_b) V_b grad W of DualSPHysics 5.4 (whose CPU code multiplies by rho_b
// where its GPU code divides: a bug). A difference form sum_b (psi_b - psi_a) V_b grad W would be exact for
// linear psi but conserves neither momentum nor E.
// Walls have no psi. Their velocity enters (div u)_a as in continuity, and the adjoint of that wall part is
// the momentum term -m_w (psi_a / rho_w) grad W, i.e. psi_b = 0 for a wall neighbour: E stays exact with
// walls too. DualSPHysics instead mirrors psi_b = psi_a at walls, which doubles the wall force against the
// wall's psi flux; measured in Shoal, that mirror drives still water in a tank to max |u|/c0 = 0.10 with 20
// particles through the walls in 8 s (tests/stability, docs/formulation.md), the adjoint form stays at rest.
// Time step: dt <= CFL h / max_a c_a (the damping rate must be resolved). Integration: psi like rho in the
// Symplectic scheme, predictor psi^{n+1/2} = psi^n + dt/2 rhs^n, corrector psi^{n+1} = psi^n + dt rhs^{n+1/2}
// (DualSPHysics' CPU code uses dt/2 in the corrector: a bug, the step would advance psi by half).
#pragma once
#include <cmath>

#include "shoal/core/vec.hpp"
#include "shoal/physics/term.hpp"

namespace shoal {

struct DivergenceCleaning : TermBase {
  using Family = family::Cleaning;
  static constexpr const char* name = "DivCleanFourtakas2025";
  real c0sq = 0, kappa = 0, inv_h = 0, floor_speed = 0;  // floor_speed = sigma c0
  struct Own {
    real psi = 0;
  };

  template <class Setup>
  static bool chosen(const Setup& s) { return s.formulation.divergence_cleaning(); }
  template <class Setup, class Kernel>
  static DivergenceCleaning build(const Setup& s, const Kernel&) {
    DivergenceCleaning t;
    t.c0sq = real(s.constants.c0 * s.constants.c0);
    t.kappa = real(s.formulation.div_clean_kp);
    t.floor_speed = real(s.formulation.div_clean_sigma * s.constants.c0);
    t.inv_h = real(1.0 / s.constants.h);
    return t;
  }
  template <class C>
  SHOAL_HD void load(const C& c, const PairSide& a, Own& own) const { own.psi = c.in.psi[a.index]; }
  template <class C, class Sums>
  SHOAL_PAIR void pair(const C& c, const PairSide& a, const Own& own, const Pair& p, Sums&, Vec3f& ace) const {
    ace += acceleration(own.psi, c.in.psi[p.b], p.mass_b, a.inv_rho, p.inv_rho_b, p.grad_w, p.wall_b);
  }
  // d psi/dt of every particle (0 for walls) and the damping speed the time step needs.
  template <class C, class Sums>
  SHOAL_HD void finish(const C& c, const PairSide& a, const Own& own, const Sums&, const CoreSums& core,
                       PairResult& out) const {
    real dpsi = 0;
    if (a.fluid) {
      out.clean_speed = local_speed(a.press, a.inv_rho);
      dpsi = rate(core.div_sum, own.psi, out.clean_speed);
    }
    c.in.dpsi[a.index] = dpsi;
  }

  // Pair acceleration of fluid particle a: -m_b (psi_a / rho_b + psi_b / rho_a) grad_a W_ab.
  SHOAL_PAIR Vec3f acceleration(real psi_a, real psi_b, real mass_b, real inv_rho_a, real inv_rho_b,
                                const Vec3f& grad_w, bool wall_b) const {
    const real psi_other = wall_b ? real(0) : psi_b;
    return grad_w * (-mass_b * (psi_a * inv_rho_b + psi_other * inv_rho_a));
  }
  // c_a = max(kappa sqrt(max(P_a, 0) / rho_a), sigma c0).
  SHOAL_HD real local_speed(real press, real inv_rho) const {
    const real local = press > 0 ? kappa * std::sqrt(press * inv_rho) : real(0);
    return local > floor_speed ? local : floor_speed;
  }
  // d psi_a / dt from the continuity sum div_sum = sum_b V_b u_ab . grad_a W_ab = -(div u)_a.
  SHOAL_HD real rate(real div_sum, real psi_a, real speed) const { return c0sq * div_sum - psi_a * speed * inv_h; }
};

namespace integrate {
SHOAL_HD inline real psi_predictor(real psi, real dpsi, real dt) { return psi + real(0.5) * dt * dpsi; }
SHOAL_HD inline real psi_corrector(real psi_n, real dpsi_half, real dt) { return psi_n + dt * dpsi_half; }
}  // namespace integrate

}  // namespace shoal
