// ALE corrective terms of shifting (Antuono et al. 2021, Comput. Fluids 216:104806; the seed's "ALE-SPH
// formulation"; DualSPHysics ShiftAdvALE, reference §5.3). XML key: ShiftAdvALE=1 (advanced shifting only).
//
// Shifting moves a particle with u + û instead of u (û = dx_shift/dt, the shifting velocity). Written in
// the frame that moves with u + û, the continuity and momentum equations gain the transport terms
//   d rho/dt = -rho div(u) + [ div(rho û) - rho div(û) ]            (= û . grad rho)
//   d u/dt   = ...         + [ div(rho u (x) û)/rho - u div(û) ]     (= (û . grad) u when rho is uniform)
// discretised, with V_b = m_b/rho_b and grad W = grad_a W_ab, as
//   div(rho û)_a       = sum_b V_b (rho_a û_a + rho_b û_b) . grad W           symmetric: conserves mass
//   div(û)_a           = sum_b V_b (û_b - û_a) . grad W                       consistent (difference) form
//   div(rho u(x)û)_a   = sum_b V_b (rho_a u_a (û_a . grad W) + rho_b u_b (û_b . grad W))
//                                                                            symmetric: conserves momentum
// Conservation: V_a div(rho û)_a and m_a div(rho u(x)û)_a / rho_a = V_a div(rho u(x)û)_a are sums of pair
// terms antisymmetric in a, b (grad_a W_ab = -grad_b W_ba), so their totals over the particles vanish.
// The seed writes the momentum flux as div(u (x) û); with the densities inside, as above, the total momentum
// m_a-weighted is conserved exactly also where rho varies (the seed's form conserves sum_a V_a (...), which
// is momentum only at uniform density; DualSPHysics puts rho0/rho_a in front of it to the same end). The
// continuum limit then differs from the seed's by u (û . grad rho)/rho, of the order of the density
// variation of weakly compressible flow (<= 1 %). Walls are not shifted (û_b = 0); wall particles get no
// ALE terms (their density is the DBC boundary condition, not a transported field).
//
// Per pair this needs two dot products; the sums are kept as
//   s_a = sum V_b û_a . grad W,  s_b = sum V_b û_b . grad W,  m = sum V_b rho_b û_b . grad W,
//   M = sum V_b rho_b u_b (û_b . grad W)
// so that  d rho/dt += rho_a s_a + m - rho_a (s_b - s_a),  d u/dt += u_a s_a + M/rho_a - u_a (s_b - s_a).
#pragma once
#include "shoal/core/vec.hpp"

namespace shoal {

struct AleAccum {
  real s_a = 0, s_b = 0, m = 0;
  Vec3f mom;
};

struct NoAleCorrection {
  static constexpr bool active = false;
  static constexpr const char* name = "";
};

struct AleCorrection {
  static constexpr bool active = true;
  static constexpr const char* name = "ALE terms";

  // shift_a, shift_b: the shifting velocities û (zero for a wall b).
  SHOAL_HD void pair(AleAccum& s, real volume_b, real rho_b, const Vec3f& vel_b, const Vec3f& shift_a,
                     const Vec3f& shift_b, const Vec3f& grad_w) const {
    const real fb = volume_b * dot(shift_b, grad_w);
    s.s_a += volume_b * dot(shift_a, grad_w);
    s.s_b += fb;
    s.m += rho_b * fb;
    s.mom += vel_b * (rho_b * fb);
  }
  // The parts, for the tests: div(rho û)_a, div(û)_a and div(rho u (x) û)_a.
  SHOAL_HD static real mass_flux(const AleAccum& s, real rho_a) { return rho_a * s.s_a + s.m; }
  SHOAL_HD static real shift_divergence(const AleAccum& s) { return s.s_b - s.s_a; }
  SHOAL_HD static Vec3f momentum_flux(const AleAccum& s, real rho_a, const Vec3f& vel_a) {
    return vel_a * (rho_a * s.s_a) + s.mom;
  }
  // What the terms add to d rho/dt and to d u/dt of fluid particle a.
  SHOAL_HD static real density_rate(const AleAccum& s, real rho_a) {
    return mass_flux(s, rho_a) - rho_a * shift_divergence(s);
  }
  SHOAL_HD static Vec3f acceleration(const AleAccum& s, real inv_rho_a, const Vec3f& vel_a) {
    return vel_a * (s.s_a - shift_divergence(s)) + s.mom * inv_rho_a;
  }
};

}  // namespace shoal
