// How the CPU runs the particle backend (backends/common/particle_backend.hpp): host arrays, OpenMP loops, the
// CPU cell list, the force loop and the free-surface pass of backends/cpu/. Memory and launches only: every
// formula lives in the functions the loops call.
#pragma once
#include <omp.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

#include "backends/common/free_surface_particle.hpp"
#include "backends/common/host_array.hpp"
#include "backends/common/particle_stages.hpp"
#include "backends/cpu/forces.hpp"
#include "backends/cpu/free_surface_pass.hpp"
#include "measure/gauges.hpp"
#include "neighbours/cell_list.hpp"
#include "model/setup.hpp"

namespace shoal {

class CpuExec {
 public:
  template <class T>
  using Array = HostArray<T>;

  explicit CpuExec(const SimulationSetup& s) {
    if (s.run.threads > 0) omp_set_num_threads(s.run.threads);
  }

  std::string describe() const {
    const char* policy = std::getenv("OMP_WAIT_POLICY");
    const char* why = std::getenv("SHOAL_WAIT_POLICY_SET");  // set by shoal's main (app/main.cpp)
    const std::string wait = why ? std::string("passive wait: ") + why
                             : policy ? std::string("OMP_WAIT_POLICY=") + policy
                             : std::getenv("GOMP_SPINCOUNT") ? std::string("GOMP_SPINCOUNT=") + std::getenv("GOMP_SPINCOUNT")
                                                             : "spinning wait: the cores were idle at the start";
    return "cpu (OpenMP, " + std::to_string(omp_get_max_threads()) + " threads, " + wait + ")";
  }

  // f(i) for i in [0, n), in parallel (static schedule: each thread a contiguous block).
  template <class F>
  void parallel_for(std::uint32_t n, F f) const {
    const long m = long(n);
#pragma omp parallel for schedule(static)
    for (long i = 0; i < m; ++i) f(std::uint32_t(i));
  }

  template <class Bad, class Flag>
  stage::InvalidScan scan(std::uint32_t n, Bad bad, Flag flag) const {
    const long m = long(n);
    long first_bad = m, flagged = 0;
#pragma omp parallel for schedule(static) reduction(min : first_bad) reduction(+ : flagged)
    for (long i = 0; i < m; ++i) {
      if (bad(std::uint32_t(i))) first_bad = std::min(first_bad, i);
      else if (flag(std::uint32_t(i))) ++flagged;
    }
    return {std::uint32_t(first_bad), std::uint32_t(flagged)};
  }

  void configure_cells(const Vec3d& min, const Vec3d& max, double support, int dim, int divisor,
                       const PeriodicBox& periodic) {
    cells_.configure(min, max, support, dim, divisor, periodic);
  }
  // order[new] = old index of the particles sorted by cell; the cell list is rebuilt for the sorted positions.
  void sort(const Array<Vec3d>& pos, std::uint32_t, Array<std::uint32_t>& order) {
    cells_.build(pos.vector(), order.vector());
  }
  NeighbourCells cells() const { return {cells_.geometry(), cells_.span(), cells_.cell_begin().data()}; }
  std::size_t cell_bytes() const { return cells_.cell_begin().capacity() * sizeof(std::uint32_t); }

  template <class Terms>
  StepMaxima forces(const Terms& t, const ParticleView& in) {
    return compute_forces(t, cells_, in);
  }

  template <class Kernel>
  void surface_pass(const Kernel& w, const SurfaceParams& p, const ParticleView& in, Array<SurfaceState>& classified,
                    Array<std::uint8_t>& scanned, Array<SurfaceState>& state) {
    detect_free_surface(w, p, cells_, in, classified.vector(), scanned.vector(), state.vector());
  }

  void gauge_sums(const std::vector<GaugeProbe>& probes, const ProbeContext& c, const Vec3d* pos, const Vec3f* vel,
                  const real* rho, const std::uint8_t* type, std::uint32_t n, std::vector<double>& sums) {
    accumulate_probes(probes, c, pos, vel, rho, type, n, sums);
  }

  void synchronize() const {}
  void check_capacity(std::size_t, std::size_t) const {}  // the host memory is checked before generation

 private:
  CellList cells_;
};

}  // namespace shoal
