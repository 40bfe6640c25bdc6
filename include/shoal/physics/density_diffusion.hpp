// Density diffusion terms D_a added to the continuity equation. XML keys: DensityDT, DensityDTvalue.
//
//   D_a = sum_b delta (2h) c0 psi_ab V_b (x_ab . grad_a W_ab) / (r^2 + eta^2)
//
// Molteni & Colagrossi (2009, Comput. Phys. Commun. 180:861), DensityDT=1:  psi_ab = rho_a - rho_b.
// Fourtakas et al. (2019, Comput. Fluids 190:346), DensityDT=2:  psi_ab = (rho_a - rho_b) + rho^H_ab,
//   rho^H_ab = rho0 [ (1 + rho0 |g_z| (z_a - z_b) / B)^(1/gamma) - 1 ]   (hydrostatic part removed).
//   "Inner fluid only": a particle with any wall neighbour gets no D_a.
// Fourtakas full, DensityDT=3: the same pair term, wall neighbours skipped, every fluid particle diffused.
// With DBC walls the Molteni term is also dropped for particles that see a wall (as DualSPHysics does:
// wall densities are not a fluid density field and would leak mass across the wall).
//
// rho^H_ab is evaluated by its Taylor series in x = rho0 |g_z| dz / B (|x| < 1e-3 for any pair inside the
// kernel support at Ma < 0.1): rho0 (x/gamma)(1 + (1-gamma) x/(2 gamma) + (1-gamma)(1-2 gamma) x^2/(6 gamma^2)).
// This is the paper's formula to float round-off (pow() in float would lose ~3 digits of rho^H to the
// cancellation in (1+x)^(1/gamma) - 1) and it avoids a pow per pair.
#pragma once
#include <cmath>

#include "shoal/core/vec.hpp"
#include "shoal/physics/term.hpp"

namespace shoal {

// Per-particle accumulator: the sum and whether a wall neighbour cancels it.
struct DiffusionAccum {
  real sum = 0;
  bool discard = false;
};

SHOAL_HD inline real diffusion_result(const DiffusionAccum& acc) { return acc.discard ? real(0) : acc.sum; }

// The hooks (term.hpp) of every diffusion term T: DensityDT = T::kind; its d rho/dt part for fluid particles.
template <class T>
struct DiffusionTerm : TermBase {
  using Family = family::Diffusion;
  using Sums = DiffusionAccum;
  real delta_2h_c0 = 0;  // delta 2h c0 (DensityDTvalue = delta)
  template <class Setup>
  static bool chosen(const Setup& s) { return int(s.formulation.diffusion) == T::kind; }
  template <class Setup, class Kernel>
  static T build(const Setup& s, const Kernel&) {
    T t;
    t.delta_2h_c0 = real(s.formulation.diffusion_delta * 2.0 * s.constants.h * s.constants.c0);
    t.setup_more(s);
    return t;
  }
  template <class Setup>
  void setup_more(const Setup&) {}
  template <class C, class Own>
  SHOAL_PAIR void pair(const C&, const PairSide& a, const Own&, const Pair& p, Sums& s, Vec3f&) const {
    static_cast<const T*>(this)->add(s, a.rho, p.rho_b, p.volume_b, dot(p.r, p.grad_w) * p.inv_r2_eta2, p.r.z,
                                     p.wall_b);
  }
  template <class C, class Own>
  SHOAL_HD void finish(const C&, const PairSide& a, const Own&, const Sums& s, const CoreSums&,
                       PairResult& out) const {
    if (a.fluid) out.drho += diffusion_result(s);
  }
};

struct MolteniColagrossi2009 : DiffusionTerm<MolteniColagrossi2009> {
  static constexpr int kind = 1;
  static constexpr const char* name = "MolteniColagrossi2009";
  // r_dot_gradw_over = (x_ab . grad W) / (r^2 + eta^2); dz = z_a - z_b.
  SHOAL_PAIR void add(DiffusionAccum& acc, real rho_a, real rho_b, real volume_b, real r_dot_gradw_over, real,
                      bool wall_b) const {
    if (wall_b) { acc.discard = true; return; }
    acc.sum += delta_2h_c0 * (rho_a - rho_b) * volume_b * r_dot_gradw_over;
  }
};

struct HydrostaticDensity {
  real rho0 = 1000, gz_over_b = 0, inv_gamma = real(1.0 / 7.0), c1 = 0, c2 = 0;
  HydrostaticDensity() = default;
  HydrostaticDensity(double rho0_, double gz_abs, double b, double gamma)
      : rho0(real(rho0_)), gz_over_b(real(rho0_ * gz_abs / b)), inv_gamma(real(1.0 / gamma)),
        c1(real((1.0 - gamma) / (2.0 * gamma))), c2(real((1.0 - gamma) * (1.0 - 2.0 * gamma) / (6.0 * gamma * gamma))) {}
  SHOAL_HD real difference(real dz) const {  // rho^H_ab
    const real x = gz_over_b * dz;
    return rho0 * x * inv_gamma * (real(1) + x * (c1 + x * c2));
  }
};

template <bool kInnerOnly>
struct FourtakasTerm : DiffusionTerm<FourtakasTerm<kInnerOnly>> {
  static constexpr int kind = kInnerOnly ? 2 : 3;
  static constexpr const char* name = kInnerOnly ? "Fourtakas2019" : "Fourtakas2019Full";
  HydrostaticDensity hydro;
  template <class Setup>
  void setup_more(const Setup& s) {
    const auto& c = s.constants;
    hydro = HydrostaticDensity(c.rho0, std::abs(c.gravity.z), c.b, c.gamma);
  }
  SHOAL_PAIR void add(DiffusionAccum& acc, real rho_a, real rho_b, real volume_b, real r_dot_gradw_over, real dz,
                      bool wall_b) const {
    if (wall_b) {
      if (kInnerOnly) acc.discard = true;
      return;
    }
    acc.sum += this->delta_2h_c0 * ((rho_a - rho_b) + hydro.difference(dz)) * volume_b * r_dot_gradw_over;
  }
};

using Fourtakas2019 = FourtakasTerm<true>;
using Fourtakas2019Full = FourtakasTerm<false>;

}  // namespace shoal
