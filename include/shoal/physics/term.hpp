// The shape every term of the force interaction has (the pressure gradient, viscosity, density diffusion,
// standard shifting's sums, divergence cleaning, the ALE terms). The interaction (backends/common/
// particle_interaction.hpp) folds over the compiled list of terms: for each particle a it loads what each term
// needs of a, calls every term's `pair` for each neighbour b within the support, then every term's `finish`.
// A term that is off is not in the list: its code is not compiled into the loop at all.
//
// A term is a struct with
//   using Family = family::X;              which slot of the formulation it fills (one term per family)
//   static constexpr const char* name;     how run.json and `shoal check` name it (its paper)
//   struct Own, struct Sums                what it keeps of particle a, and its running sums over a's pairs
//                                          (TermBase gives empty ones)
//   template <class Setup> static bool chosen(const Setup&)    whether the case's XML selects it
//   template <class Setup> static T build(const Setup&)        its parameters, from the case
//   load(c, a, own)                        fills Own for particle a (once per particle)
//   pair(c, a, own, p, sums, ace)          one fluid particle a and one neighbour p; may add to a's acceleration
//   finish(c, a, own, sums, core, out)     after the last pair: adds to out.ace / out.drho, writes its own
//                                          per-particle outputs (every particle, walls too)
//   template <class List> static constexpr bool fits()   whether it can be compiled with the other terms
//   fields, has_after, after(c, i)         the fields of particle_fields.hpp it needs (need Term, by name), and a
//                                          per-particle pass right after the interaction (e.g. SPS: the next
//                                          stresses from this interaction's strain rates)
// where c holds `kernel` and `in` (the particle arrays, backends/common/particle_view.hpp). Every hook has a
// no-op default in TermBase. Adding a term: docs/architecture.md.
#pragma once
#include <cstdint>

#include "shoal/core/vec.hpp"

namespace shoal {

namespace family {
struct Pressure { static constexpr const char* key = "pressure"; };
struct Viscosity { static constexpr const char* key = "viscosity"; };
struct Shifting { static constexpr const char* key = "shifting"; };
struct Cleaning { static constexpr const char* key = "cleaning"; };
struct Ale { static constexpr const char* key = "ale"; };
struct Diffusion { static constexpr const char* key = "diffusion"; };
}  // namespace family

// What particle a brings to each of its pairs, whatever the terms.
struct PairSide {
  Vec3d pos;
  Vec3f vel;
  real rho = 0, press = 0, inv_rho = 0;
  real tensile = 0;  // the cubic spline's tensile correction R_a (kernels.hpp)
  bool fluid = true;
  std::uint32_t index = 0;
};

// One pair (a, b) within the support, as every term sees it.
struct Pair {
  Vec3f r;                // x_a - x_b
  real r2 = 0, dist = 0;  // |x_ab|^2, |x_ab|
  real inv_r2_eta2 = 0;   // 1 / (r^2 + eta^2)
  Vec3f grad_w;           // grad_a W_ab
  Vec3f vel_b, vel_ab;    // u_b, u_a - u_b
  real rho_b = 0, press_b = 0, inv_rho_b = 0, mass_b = 0, volume_b = 0;
  std::uint8_t type_b = 0;
  bool wall_b = false, fixed_b = false;  // b is a wall particle, a fixed one
  std::uint32_t b = 0;
};

// The sums every particle has (continuity and the time step's viscous limit), whatever the terms.
struct CoreSums {
  Vec3f ace;         // what the terms' pair hooks added
  real div_sum = 0;  // sum_b V_b u_ab . grad_a W_ab
  real visc_dt = 0;  // max_b u_ab . x_ab / (r^2 + eta^2)
};

// The result for particle a: SPH acceleration (without gravity), d rho/dt and the per-particle maxima the
// time step needs.
struct PairResult {
  Vec3f ace;
  real drho = 0;
  real ace_norm = 0, vel_norm = 0, visc_dt = 0;
  real clean_speed = 0;  // divergence cleaning's damping speed c_a (0 without it)
};

struct NoData {};

// The no-op defaults of every hook.
struct TermBase {
  using Own = NoData;
  using Sums = NoData;
  static constexpr const char* fields = "";  // the per-particle fields it needs beyond the state (names)
  static constexpr bool has_after = false;   // it has a pass after the interaction (after(c, i))
  template <class List>
  static constexpr bool fits() { return true; }
  template <class... A>
  SHOAL_HD void load(const A&...) const {}
  template <class... A>
  SHOAL_HD void pair(A&&...) const {}
  template <class... A>
  SHOAL_HD void finish(A&&...) const {}
};

}  // namespace shoal
