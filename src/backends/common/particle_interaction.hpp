// The per-pair sum of the force interaction, written once for both backends: the CPU loop (OpenMP over
// particles) and the CUDA kernel (one thread per particle) each gather a particle's neighbours and call
// add_neighbour() for every candidate, then finish(). Terms are template parameters: an unused one is an
// empty type and compiles to nothing.
#pragma once
#include <cstdint>

#include "backends/common/particle_view.hpp"
#include "neighbours/grid_geometry.hpp"
#include "shoal/physics/continuity.hpp"
#include "shoal/physics/density_diffusion.hpp"
#include "shoal/physics/divergence_cleaning.hpp"
#include "shoal/physics/kernels.hpp"
#include "shoal/physics/pressure_gradient.hpp"
#include "shoal/physics/shifting.hpp"
#include "shoal/physics/viscosity.hpp"
#include "solver/particles.hpp"

namespace shoal {

template <class Kernel, class Viscosity, class Diffusion, class Shifting = NoShifting,
          class Cleaning = NoDivergenceCleaning>
struct ForceTerms {
  using KernelType = Kernel;
  using ShiftingType = Shifting;
  using CleaningType = Cleaning;
  Kernel kernel;
  Viscosity viscosity;
  Diffusion diffusion;
  Shifting shifting;
  Cleaning cleaning;
  real support2 = 0, eta2 = 0, mass_fluid = 0, mass_bound = 0;
  bool two_d = true;
};

SHOAL_HD inline real hd_max(real a, real b) { return a > b ? a : b; }

// What particle a brings to each of its pairs.
struct PairSide {
  Vec3d pos;
  Vec3f vel;
  real rho = 0, press = 0, inv_rho = 0, tensile = 0, psi = 0;
  bool fluid = true;
};

// Running sums of particle a over its neighbours.
struct PairSums {
  Vec3f ace;
  real div_sum = 0;
  real visc_dt = 0;
  DiffusionAccum diff;
  ShiftAccum shift;
};

// The result for particle a: SPH acceleration (without gravity), d rho/dt, shifting sums and the
// per-particle maxima the time step needs.
struct PairResult {
  Vec3f ace;
  real drho = 0;
  ShiftAccum shift;
  real dpsi = 0;  // divergence cleaning
  real ace_norm = 0, vel_norm = 0, visc_dt = 0, clean_speed = 0;
};

// psi of particle b when divergence cleaning is on (0, and no load, when it is off).
template <class Terms, class Input>
SHOAL_HD inline real psi_of(const Input& in, std::uint32_t b) {
  if constexpr (Terms::CleaningType::active) return in.psi[b];
  else return real(0);
}

template <class Terms>
SHOAL_HD inline PairSide make_side(const Terms& t, const Vec3d& pos, const Vec3f& vel, real rho, real press,
                                   real inv_rho, std::uint8_t type, real psi = 0) {
  PairSide a;
  a.pos = pos; a.vel = vel; a.rho = rho; a.press = press; a.inv_rho = inv_rho; a.fluid = type == kFluid; a.psi = psi;
  if constexpr (Terms::KernelType::has_tensile_correction) a.tensile = Terms::KernelType::tensile_r(press, rho);
  (void)t;
  return a;
}

// One candidate neighbour b (the caller need not filter by distance: this does).
template <class Terms>
SHOAL_HD inline void add_neighbour(const Terms& t, const PairSide& a, PairSums& s, const Vec3d& pos_b,
                                   const Vec3f& vel_b, real rho_b, real press_b, real inv_rho_b, std::uint8_t type_b,
                                   real psi_b = 0) {
  const Vec3f r(a.pos - pos_b);  // difference in double, then rounded: exact to float anywhere in the domain
  const real r2 = norm2(r);
  if (r2 > t.support2 || r2 < real(1e-18)) return;
  const bool wall_b = type_b != kFluid;
  if (!a.fluid && wall_b) return;  // walls see only fluid
  const real dist = std::sqrt(r2);
  const Vec3f grad_w = r * t.kernel.grad_factor(dist);
  const Vec3f vel_ab = a.vel - vel_b;
  const real mass_b = wall_b ? t.mass_bound : t.mass_fluid;
  const real volume_b = mass_b * inv_rho_b;
  const real inv_r2_eta2 = real(1) / (r2 + t.eta2);
  s.div_sum += continuity::pair(volume_b, vel_ab, grad_w);
  s.visc_dt = hd_max(s.visc_dt, dot(vel_ab, r) * inv_r2_eta2);
  if (!a.fluid) return;

  real coef = pressure_gradient::symmetric_coef(a.press, press_b, a.inv_rho, inv_rho_b);
  if constexpr (Terms::KernelType::has_tensile_correction)
    coef += t.kernel.tensile_f4(dist) * (a.tensile + Terms::KernelType::tensile_r(press_b, rho_b));
  s.ace -= grad_w * (mass_b * coef);
  s.ace += t.viscosity.pair(r, inv_r2_eta2, vel_ab, a.rho, rho_b, mass_b, grad_w, wall_b);
#ifndef SHOAL_NO_DENSITY_DIFFUSION_CODE  // defined only by the benchmark build that proves "off costs nothing"
  t.diffusion.pair(s.diff, a.rho, rho_b, volume_b, dot(r, grad_w) * inv_r2_eta2, r.z, real(0), wall_b);
#endif
  if constexpr (Terms::ShiftingType::active)
    t.shifting.pair(s.shift, volume_b, grad_w, dot(r, grad_w), wall_b, type_b == kFixedBound);
  if constexpr (Terms::CleaningType::active)
    s.ace += t.cleaning.pair(a.psi, psi_b, mass_b, a.inv_rho, inv_rho_b, grad_w, wall_b);
  (void)psi_b;
}

template <class Terms>
SHOAL_HD inline PairResult finish(const Terms& t, const PairSide& a, const PairSums& s) {
  PairResult out;
  Vec3f ace = s.ace;
  if (t.two_d) ace.y = 0;
  out.ace = a.fluid ? ace : Vec3f();
  out.drho = a.rho * s.div_sum;
#ifndef SHOAL_NO_DENSITY_DIFFUSION_CODE
  if (a.fluid) out.drho += diffusion_result(s.diff);
#endif
  out.shift = s.shift;
  out.visc_dt = s.visc_dt;
  if (a.fluid) {
    out.ace_norm = norm(out.ace);
    out.vel_norm = norm(a.vel);
    if constexpr (Terms::CleaningType::active) {
      out.clean_speed = t.cleaning.local_speed(a.press, a.inv_rho);
      out.dpsi = t.cleaning.rate(s.div_sum, a.psi, out.clean_speed);
    }
  }
  return out;
}

// The whole interaction of particle a, the loop body of both backends: its neighbour rows from the cell
// list (begin[c]..begin[c+1] the particles of cell c), each seen from a's image across a periodic side, summed
// and finished; the result is stored in out[a].
template <class Terms>
SHOAL_HD inline PairResult interact_particle(const Terms& t, const GridGeometry& geo, int span, const std::uint32_t* begin,
                                             const InteractionInput& in, const InteractionOutput& out, std::uint32_t a) {
  const PairSide side = make_side(t, in.pos[a], in.vel[a], in.rho[a], in.press[a], in.inv_rho[a], in.type[a],
                                  psi_of<Terms>(in, a));
  PairSums sums;
  for_each_neighbour_row(geo, span, begin, side.pos, [&](std::uint32_t first, std::uint32_t last, const Vec3d& shift) {
    PairSide here = side;  // a's image across a periodic side (shift is zero elsewhere)
    here.pos += shift;
    for (std::uint32_t b = first; b < last; ++b)
      add_neighbour(t, here, sums, in.pos[b], in.vel[b], in.rho[b], in.press[b], in.inv_rho[b], in.type[b],
                    psi_of<Terms>(in, b));
  });
  const PairResult r = finish(t, side, sums);
  out.ace[a] = r.ace;
  out.drho[a] = r.drho;
  if constexpr (Terms::ShiftingType::active) out.shift[a] = r.shift;
  if constexpr (Terms::CleaningType::active) out.dpsi[a] = r.dpsi;
  return r;
}

}  // namespace shoal
