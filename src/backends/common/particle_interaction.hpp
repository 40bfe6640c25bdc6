// The per-pair sum of the force interaction, written once for both backends: the CPU loop (OpenMP over
// particles) and the CUDA kernel (one thread per particle) each gather a particle's neighbours and call
// add_neighbour() for every candidate, then finish(). Terms are template parameters: an unused one is an
// empty type and compiles to nothing.
#pragma once
#include <cstdint>
#include <type_traits>

#include "backends/common/particle_view.hpp"
#include "neighbours/grid_geometry.hpp"
#include "shoal/physics/ale.hpp"
#include "shoal/physics/continuity.hpp"
#include "shoal/physics/density_diffusion.hpp"
#include "shoal/physics/divergence_cleaning.hpp"
#include "shoal/physics/kernels.hpp"
#include "shoal/physics/non_conservative_pressure.hpp"
#include "shoal/physics/pressure_gradient.hpp"
#include "shoal/physics/shifting.hpp"
#include "shoal/physics/viscosity.hpp"
#include "model/particles.hpp"

namespace shoal {

template <class Kernel, class Viscosity, class Diffusion, class Shifting = NoShifting,
          class Cleaning = NoDivergenceCleaning, class Ale = NoAleCorrection, class Pressure = SymmetricPressure>
struct ForceTerms {
  using KernelType = Kernel;
  using ShiftingType = Shifting;
  using CleaningType = Cleaning;
  using AleType = Ale;
  using PressureType = Pressure;
  Kernel kernel;
  Viscosity viscosity;
  Diffusion diffusion;
  Shifting shifting;
  Cleaning cleaning;
  Ale ale;
  Pressure pressure;
  real support2 = 0, eta2 = 0, mass_fluid = 0, mass_bound = 0;
  bool two_d = true;
};

SHOAL_HD inline real hd_max(real a, real b) { return a > b ? a : b; }

struct NoSums {};  // the sums of a term that is off: nothing

// What particle a brings to each of its pairs.
struct PairSide {
  Vec3d pos;
  Vec3f vel;
  Vec3f shift;  // advanced shifting's displacement of a (ALE terms only)
  real rho = 0, press = 0, inv_rho = 0, tensile = 0, psi = 0;
  bool fluid = true;
  bool interior = false;  // takes the non-conservative pressure (NonConservativePressure::interior)
};

// Running sums of particle a over its neighbours; the sums of a term that is off are empty.
template <class Terms>
struct PairSums {
  Vec3f ace;
  real div_sum = 0;
  real visc_dt = 0;
  DiffusionAccum diff;
  ShiftAccum shift;
  std::conditional_t<Terms::AleType::active, AleAccum, NoSums> ale;
  std::conditional_t<Terms::PressureType::active, NcPressureAccum, NoSums> ncp;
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

// Advanced shifting's displacement of particle b when the ALE terms are on (zero, and no load, otherwise).
template <class Terms, class Input>
SHOAL_HD inline Vec3f shift_of(const Input& in, std::uint32_t b) {
  if constexpr (Terms::AleType::active) return in.shift_disp[b];
  else return Vec3f();
}

template <class Terms>
SHOAL_HD inline PairSide make_side(const Terms& t, const InteractionInput& in, std::uint32_t a) {
  PairSide s;
  s.pos = in.pos[a]; s.vel = in.vel[a]; s.rho = in.rho[a]; s.press = in.press[a]; s.inv_rho = in.inv_rho[a];
  s.fluid = in.type[a] == kFluid;
  s.psi = psi_of<Terms>(in, a);
  s.shift = shift_of<Terms>(in, a);
  if constexpr (Terms::PressureType::active) s.interior = t.pressure.interior(in.surface[a]);
  if constexpr (Terms::KernelType::has_tensile_correction) s.tensile = Terms::KernelType::tensile_r(s.press, s.rho);
  (void)t;
  return s;
}

// One candidate neighbour b (the caller need not filter by distance: this does).
template <class Terms>
SHOAL_HD inline void add_neighbour(const Terms& t, const PairSide& a, PairSums<Terms>& s, const InteractionInput& in,
                                   std::uint32_t b) {
  const Vec3f r(a.pos - in.pos[b]);  // difference in double, then rounded: exact to float anywhere in the domain
  const real r2 = norm2(r);
  if (r2 > t.support2 || r2 < real(1e-18)) return;
  const std::uint8_t type_b = in.type[b];
  const bool wall_b = type_b != kFluid;
  if (!a.fluid && wall_b) return;  // walls see only fluid
  const Vec3f vel_b = in.vel[b];
  const real rho_b = in.rho[b], press_b = in.press[b], inv_rho_b = in.inv_rho[b];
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
  if constexpr (Terms::PressureType::active)
    t.pressure.pair(s.ncp, grad_w * (-mass_b * coef), volume_b, a.press, press_b, grad_w, r, t.kernel.w(dist));
  else
    s.ace -= grad_w * (mass_b * coef);
  s.ace += t.viscosity.pair(r, inv_r2_eta2, vel_ab, a.rho, rho_b, mass_b, grad_w, wall_b);
#ifndef SHOAL_NO_DENSITY_DIFFUSION_CODE  // defined only by the benchmark build that proves "off costs nothing"
  t.diffusion.pair(s.diff, a.rho, rho_b, volume_b, dot(r, grad_w) * inv_r2_eta2, r.z, real(0), wall_b);
#endif
  if constexpr (Terms::ShiftingType::active)
    t.shifting.pair(s.shift, volume_b, grad_w, dot(r, grad_w), wall_b, type_b == kFixedBound);
  if constexpr (Terms::CleaningType::active)
    s.ace += t.cleaning.pair(a.psi, psi_of<Terms>(in, b), mass_b, a.inv_rho, inv_rho_b, grad_w, wall_b);
  if constexpr (Terms::AleType::active)  // walls carry a zero displacement
    t.ale.pair(s.ale, volume_b, a.rho, rho_b, a.vel, vel_b, a.shift, shift_of<Terms>(in, b), grad_w);
}

template <class Terms>
SHOAL_HD inline PairResult finish(const Terms& t, const PairSide& a, const PairSums<Terms>& s,
                                  const InteractionInput& in) {
  PairResult out;
  Vec3f ace = s.ace;
  real drho = a.rho * s.div_sum;
  if (a.fluid) {
    if constexpr (Terms::PressureType::active)
      ace += t.pressure.acceleration(s.ncp, a.interior, t.mass_fluid * a.inv_rho, a.inv_rho);
    if constexpr (Terms::AleType::active) {  // the sums hold displacements: /dt makes them velocities
      ace += t.ale.acceleration(s.ale, a.inv_rho, a.vel) * in.inv_dt;
      drho += t.ale.density_rate(s.ale, a.rho) * in.inv_dt;
    }
  }
  (void)in;
  if (t.two_d) ace.y = 0;
  out.ace = a.fluid ? ace : Vec3f();
  out.drho = drho;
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
  const PairSide side = make_side(t, in, a);
  PairSums<Terms> sums;
  for_each_neighbour_row(geo, span, begin, side.pos, [&](std::uint32_t first, std::uint32_t last, const Vec3d& shift) {
    PairSide here = side;  // a's image across a periodic side (shift is zero elsewhere)
    here.pos += shift;
    for (std::uint32_t b = first; b < last; ++b) add_neighbour(t, here, sums, in, b);
  });
  const PairResult r = finish(t, side, sums, in);
  out.ace[a] = r.ace;
  out.drho[a] = r.drho;
  if constexpr (Terms::ShiftingType::active) out.shift[a] = r.shift;
  if constexpr (Terms::CleaningType::active) out.dpsi[a] = r.dpsi;
  return r;
}

}  // namespace shoal
