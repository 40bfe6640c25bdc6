// The force interaction on the CPU: a gather loop over particles (OpenMP), each particle summing the
// pair terms of its neighbours from the cell list. Every pair is evaluated from both sides, so no
// particle's sums depend on another thread: results are identical for any schedule.
// Terms are template parameters: an unused one is an empty type and compiles to nothing.
#pragma once
#include <algorithm>
#include <cmath>

#include "backends/cpu/particle_view.hpp"
#include "neighbours/cell_list.hpp"
#include "shoal/physics/continuity.hpp"
#include "shoal/physics/density_diffusion.hpp"
#include "shoal/physics/kernels.hpp"
#include "shoal/physics/pressure_gradient.hpp"
#include "shoal/physics/viscosity.hpp"
#include "solver/particles.hpp"

namespace shoal {

template <class Kernel, class Viscosity, class Diffusion, class Shifting = NoShifting>
struct ForceTerms {
  Kernel kernel;
  Viscosity viscosity;
  Diffusion diffusion;
  Shifting shifting;
  real support2 = 0, eta2 = 0, mass_fluid = 0, mass_bound = 0;
  bool two_d = true;
};

template <class Kernel, class Viscosity, class Diffusion, class Shifting>
StepMaxima compute_forces(const ForceTerms<Kernel, Viscosity, Diffusion, Shifting>& t, const CellList& cells,
                          const InteractionInput& in, const InteractionOutput& out) {
  double ace_max = 0, vel_max = 0, visc_max = 0;
  const long n = long(in.n);
#pragma omp parallel for schedule(dynamic, 256) reduction(max : ace_max, vel_max, visc_max)
  for (long a = 0; a < n; ++a) {
    const Vec3d pos_a = in.pos[a];
    const Vec3f vel_a = in.vel[a];
    const real rho_a = in.rho[a];
    const bool fluid_a = in.type[a] == kFluid;
    Vec3f ace;
    real div_sum = 0;
    DiffusionAccum diff;
    ShiftAccum shift;
    real visc_dt = 0;
    real tensile_a = 0;
    if constexpr (Kernel::has_tensile_correction) tensile_a = Kernel::tensile_r(in.press[a], rho_a);
    const real p_a = in.press[a];
    const real inv_rho_a = in.inv_rho[a];

    cells.for_each_neighbour_range(pos_a, [&](std::uint32_t first, std::uint32_t last) {
      for (std::uint32_t b = first; b < last; ++b) {
        const Vec3f r(pos_a - in.pos[b]);
        const real r2 = norm2(r);
        if (r2 > t.support2 || r2 < real(1e-18)) continue;
        const bool wall_b = in.type[b] != kFluid;
        if (!fluid_a && wall_b) continue;  // walls see only fluid
        const real dist = std::sqrt(r2);
        const Vec3f grad_w = r * t.kernel.grad_factor(dist);
        const Vec3f vel_ab = vel_a - in.vel[b];
        const real rho_b = in.rho[b];
        const real inv_rho_b = in.inv_rho[b];
        const real mass_b = wall_b ? t.mass_bound : t.mass_fluid;
        const real volume_b = mass_b * inv_rho_b;
        const real inv_r2_eta2 = real(1) / (r2 + t.eta2);
        div_sum += continuity::pair(volume_b, vel_ab, grad_w);
        visc_dt = std::max(visc_dt, dot(vel_ab, r) * inv_r2_eta2);
        if (!fluid_a) continue;

        real coef = pressure_gradient::symmetric_coef(p_a, in.press[b], inv_rho_a, inv_rho_b);
        if constexpr (Kernel::has_tensile_correction)
          coef += t.kernel.tensile_f4(dist) * (tensile_a + Kernel::tensile_r(in.press[b], rho_b));
        ace -= grad_w * (mass_b * coef);
        ace += t.viscosity.pair(r, inv_r2_eta2, vel_ab, rho_a, rho_b, mass_b, grad_w, wall_b);
#ifndef SHOAL_NO_DENSITY_DIFFUSION_CODE  // defined only by the benchmark build that proves "off costs nothing"
        if constexpr (Diffusion::active)
          t.diffusion.pair(diff, rho_a, rho_b, volume_b, dot(r, grad_w) * inv_r2_eta2, r.z, real(0), wall_b);
#endif
        if constexpr (Shifting::active)
          t.shifting.pair(shift, volume_b, grad_w, dot(r, grad_w), wall_b, in.type[b] == kFixedBound);
      }
    });

    if (t.two_d) ace.y = 0;
    out.ace[a] = fluid_a ? ace : Vec3f();
    out.drho[a] = rho_a * div_sum;
#ifndef SHOAL_NO_DENSITY_DIFFUSION_CODE
    if constexpr (Diffusion::active)
      if (fluid_a) out.drho[a] += diffusion_result(diff);
#endif
    if constexpr (Shifting::active) out.shift[a] = shift;
    visc_max = std::max(visc_max, double(visc_dt));
    if (fluid_a) {
      ace_max = std::max(ace_max, double(norm(ace)));
      vel_max = std::max(vel_max, double(norm(vel_a)));
    }
  }
  return {ace_max, vel_max, visc_max};
}

}  // namespace shoal
