// The force interaction on the CPU: a gather loop over particles (OpenMP), each particle summing the
// pair terms of its neighbours from the cell list (backends/common/particle_interaction.hpp, shared with
// the CUDA kernel). Every pair is evaluated from both sides, so no particle's sums depend on another
// thread: results are identical for any schedule.
#pragma once
#include <algorithm>

#include "backends/common/particle_interaction.hpp"
#include "backends/common/particle_view.hpp"
#include "neighbours/cell_list.hpp"

namespace shoal {

template <class Terms>
StepMaxima compute_forces(const Terms& t, const CellList& cells, const InteractionInput& in,
                          const InteractionOutput& out) {
  double ace_max = 0, vel_max = 0, visc_max = 0, clean_max = 0;
  const long n = long(in.n);
#pragma omp parallel for schedule(dynamic, 256) reduction(max : ace_max, vel_max, visc_max, clean_max)
  for (long a = 0; a < n; ++a) {
    const PairSide side = make_side(t, in.pos[a], in.vel[a], in.rho[a], in.press[a], in.inv_rho[a], in.type[a],
                                    psi_of<Terms>(in, std::uint32_t(a)));
    PairSums sums;
    cells.for_each_neighbour_range(side.pos, [&](std::uint32_t first, std::uint32_t last, const Vec3d& shift) {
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
    if constexpr (Terms::CleaningType::active) {
      out.dpsi[a] = r.dpsi;
      clean_max = std::max(clean_max, double(r.clean_speed));
    }
    ace_max = std::max(ace_max, double(r.ace_norm));
    vel_max = std::max(vel_max, double(r.vel_norm));
    visc_max = std::max(visc_max, double(r.visc_dt));
  }
  return {ace_max, vel_max, visc_max, clean_max};
}

}  // namespace shoal
