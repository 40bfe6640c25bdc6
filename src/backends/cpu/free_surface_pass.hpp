// The free-surface pre-interaction pass on the CPU (advanced shifting): three OpenMP loops over the
// particles, each calling the shared per-particle functions (backends/common/free_surface_particle.hpp).
#pragma once
#include <vector>

#include "backends/common/free_surface_particle.hpp"
#include "neighbours/cell_list.hpp"

namespace shoal {

// The intermediate results of the pass, kept by the caller so that no step allocates.
struct SurfaceScratch {
  std::vector<SurfaceState> classified;
  std::vector<std::uint8_t> type;
};

// classified and type hold the pass's intermediate results (kept by the caller so that no step allocates).
template <class Kernel>
void detect_free_surface(const Kernel& w, const SurfaceParams& p, const CellList& cells, const ParticleView& in,
                         std::vector<SurfaceState>& classified, std::vector<std::uint8_t>& type,
                         std::vector<SurfaceState>& state) {
  const long n = long(in.n);
  const NeighbourCells nc{cells.geometry(), cells.span(), cells.cell_begin().data()};
  classified.resize(in.n);
  type.resize(in.n);
#pragma omp parallel for schedule(dynamic, 256)
  for (long a = 0; a < n; ++a) classified[a] = surface_classify(w, p, nc, in, std::uint32_t(a));
#pragma omp parallel for schedule(dynamic, 256)
  for (long a = 0; a < n; ++a) type[a] = surface_scan(p, nc, in, classified.data(), std::uint32_t(a));
  state.resize(in.n);
#pragma omp parallel for schedule(dynamic, 256)
  for (long a = 0; a < n; ++a) state[a] = surface_smooth(w, p, nc, in, classified.data(), type.data(), std::uint32_t(a));
}

template <class Kernel>
void detect_free_surface(const Kernel& w, const SurfaceParams& p, const CellList& cells, const ParticleView& in,
                         std::vector<SurfaceState>& state, SurfaceScratch& scratch) {
  detect_free_surface(w, p, cells, in, scratch.classified, scratch.type, state);
}

}  // namespace shoal
