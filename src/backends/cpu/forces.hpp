// The force interaction on the CPU: a gather loop over particles (OpenMP), each particle summing the
// pair terms of its neighbours from the cell list (backends/common/particle_interaction.hpp, shared with
// the CUDA kernel). Every pair is evaluated from both sides, so no particle's sums depend on another
// thread: results are identical for any schedule.
#pragma once
#include <algorithm>

#include "backends/common/particle_interaction.hpp"
#include "backends/common/particle_view.hpp"
#include "neighbours/cell_list.hpp"
#include "shoal/physics/time_step.hpp"

namespace shoal {

template <class Terms>
StepMaxima compute_forces(const Terms& t, const CellList& cells, const ParticleView& in) {
  double ace_max = 0, vel_max = 0, visc_max = 0, clean_max = 0;
  const long n = long(in.n);
#pragma omp parallel for schedule(dynamic, 256) reduction(max : ace_max, vel_max, visc_max, clean_max)
  for (long a = 0; a < n; ++a) {
    if (in.halo && in.halo[a]) continue;  // another rank's particle: its sums are that rank's
    const PairResult r =
        interact_particle(t, cells.geometry(), cells.span(), cells.cell_begin().data(), in, std::uint32_t(a));
    clean_max = std::max(clean_max, double(r.clean_speed));
    ace_max = std::max(ace_max, double(r.ace_norm));
    vel_max = std::max(vel_max, double(r.vel_norm));
    visc_max = std::max(visc_max, double(r.visc_dt));
  }
  return {ace_max, vel_max, visc_max, clean_max};
}

}  // namespace shoal
