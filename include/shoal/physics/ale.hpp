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
// Two forms (XML ShiftAdvALE = 1 or 2), the same pair sums:
//  1 (the seed's, as DualSPHysics 5.4): div(û) in the difference form above. Each symmetric sum has the
//    zeroth-order error of its operator, f_a sum_b V_b grad W = f_a grad C (C = sum V_b W, the particle
//    concentration), which the difference form does not have, so the density rate carries the extra
//    2 rho_a û_a . grad C and the acceleration 2 u_a û_a . grad C. With û = A h^2 grad C / dt that is
//    2 A h^2 |grad C|^2 / dt: zero in a regular lattice, O(c0/h) where the support is cut (surface, splash).
//    Measured (docs/stability.md): a drop into a pool reaches rho/rho0 0.93-1.05 with it, 0.98-1.01 with form 2.
//  2 ("paired", Shoal's): every divergence with the same symmetric operator, div(û)_a = sum V_b (û_a + û_b)
//    . grad W and the momentum's u div(rho û) with the continuity's div(rho û), so that the zeroth-order
//    errors cancel term by term:
//      d rho/dt += sum V_b (rho_b - rho_a) û_b . grad W                                    (= û . grad rho)
//      d u/dt   += sum V_b (rho_b / rho_a) (u_b - u_a) (û_b . grad W)                      (= (û . grad) u)
//    first-order consistent like the difference forms; the mass flux and the momentum flux are the same
//    conservative sums as in form 1, but the sum of the two parts is not a pair-antisymmetric sum, so total
//    momentum is not conserved to round-off by the ALE terms of form 2 (their total is of the size of the
//    consistent (û . grad) u itself).
// Per pair this needs two dot products; the sums are kept as (f_b = V_b û_b . grad W)
//   s_a = sum V_b û_a . grad W,  s_b = sum f_b,  dm = sum f_b (rho_b - rho_a),  dM = sum f_b rho_b (u_b - u_a)
// (differences inside the sums: in float, rho_b and u_b are close to rho_a and u_a, and a difference of the
// totals would lose those digits), so that
//   form 1:  d rho/dt += 2 rho_a s_a + dm,   d u/dt += 2 u_a s_a + (dM + u_a dm) / rho_a
//   form 2:  d rho/dt += dm,                 d u/dt += dM / rho_a.
#pragma once
#include "shoal/core/vec.hpp"
#include "shoal/physics/term.hpp"

namespace shoal {

struct AleAccum {
  real s_a = 0, s_b = 0, dm = 0;
  Vec3f dmom;
};

struct AleCorrection : TermBase {
  using Family = family::Ale;
  static constexpr const char* name = "AleAntuono2021";
  using Sums = AleAccum;
  struct Own {
    Vec3f shift;  // advanced shifting's displacement of a in this step (in.adv_shift)
  };
  bool paired = false;  // form 2 (see above); false: form 1, the seed's

  template <class Setup>
  static bool chosen(const Setup& s) { return s.formulation.advanced_shifting() && s.formulation.shift_adv_ale; }
  template <class Setup, class Kernel>
  static AleCorrection build(const Setup& s, const Kernel&) {
    AleCorrection t;
    t.paired = s.formulation.shift_adv_ale_paired;
    return t;
  }
  // Advanced shifting's own pass makes the displacements; standard shifting's sums cannot run beside it.
  template <class List>
  static constexpr bool fits() { return !List::template has<family::Shifting>; }
  template <class C>
  SHOAL_HD void load(const C& c, const PairSide& a, Own& own) const { own.shift = c.in.adv_shift[a.index]; }
  // The sums hold displacements (walls carry a zero one): 1/dt in finish makes them velocities.
  template <class C>
  SHOAL_PAIR void pair(const C& c, const PairSide& a, const Own& own, const Pair& p, Sums& s, Vec3f&) const {
    add(s, p.volume_b, a.rho, p.rho_b, a.vel, p.vel_b, own.shift, c.in.adv_shift[p.b], p.grad_w);
  }
  template <class C>
  SHOAL_HD void finish(const C& c, const PairSide& a, const Own&, const Sums& s, const CoreSums&,
                       PairResult& out) const {
    if (!a.fluid) return;
    out.ace += acceleration(s, a.inv_rho, a.vel) * c.in.inv_dt;
    out.drho += density_rate(s, a.rho) * c.in.inv_dt;
  }

  // shift_a, shift_b: the shifting velocities û (zero for a wall b).
  SHOAL_PAIR void add(AleAccum& s, real volume_b, real rho_a, real rho_b, const Vec3f& vel_a, const Vec3f& vel_b,
                       const Vec3f& shift_a, const Vec3f& shift_b, const Vec3f& grad_w) const {
    const real fb = volume_b * dot(shift_b, grad_w);
    s.s_a += volume_b * dot(shift_a, grad_w);
    s.s_b += fb;
    s.dm += fb * (rho_b - rho_a);
    s.dmom += (vel_b - vel_a) * (fb * rho_b);
  }
  // The parts, for the tests: div(rho û)_a, div(û)_a (difference and symmetric) and div(rho u (x) û)_a.
  SHOAL_HD static real mass_flux(const AleAccum& s, real rho_a) { return rho_a * (s.s_a + s.s_b) + s.dm; }
  SHOAL_HD static real shift_divergence(const AleAccum& s) { return s.s_b - s.s_a; }
  SHOAL_HD static real shift_divergence_symmetric(const AleAccum& s) { return s.s_a + s.s_b; }
  SHOAL_HD static Vec3f momentum_flux(const AleAccum& s, real rho_a, const Vec3f& vel_a) {
    return vel_a * (rho_a * (s.s_a + s.s_b) + s.dm) + s.dmom;
  }
  // What the terms add to d rho/dt and to d u/dt of fluid particle a.
  SHOAL_HD real density_rate(const AleAccum& s, real rho_a) const {
    return paired ? s.dm : real(2) * rho_a * s.s_a + s.dm;
  }
  SHOAL_HD Vec3f acceleration(const AleAccum& s, real inv_rho_a, const Vec3f& vel_a) const {
    if (paired) return s.dmom * inv_rho_a;
    return vel_a * (real(2) * s.s_a) + (s.dmom + vel_a * s.dm) * inv_rho_a;
  }
};

}  // namespace shoal
