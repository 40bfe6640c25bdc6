// How a GPU runs the particle backend (backends/common/particle_backend.hpp): device arrays, loops launched as
// CUDA kernels of the backend's lambdas, the GPU cell list, and the kernels of the force loop, the free-surface
// pass and the gauges (backends/cuda/kernels.cuh). Host <-> device copies happen only when the solver downloads
// (output steps), for the gauges' sums and for the few scalars each step needs (the time-step maxima, the
// invalid-particle scan).
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "backends/common/particle_stages.hpp"
#include "backends/cuda/device_array.hpp"
#include "backends/cuda/gpu_cell_list.cuh"
#include "backends/cuda/kernels.cuh"
#include "measure/gauge_probe.hpp"
#include "model/setup.hpp"
#include "shoal/physics/time_step.hpp"

namespace shoal {

class CudaExec {
 public:
  template <class T>
  using Array = cuda::DeviceArray<T>;

  // Selects the setup's GPU; throws std::runtime_error (saying why) when there is none.
  explicit CudaExec(const SimulationSetup& s);

  std::string describe() const;

  template <class F>
  void parallel_for(std::uint32_t n, F f) const {
    if (n == 0) return;
    cuda::for_each_kernel<<<cuda::blocks_for(n), cuda::kThreads>>>(n, f);
    cuda::check(cudaGetLastError(), "particle loop");
  }

  template <class Bad, class Flag>
  stage::InvalidScan scan(std::uint32_t n, Bad bad, Flag flag) {
    const unsigned init[2] = {n, 0};
    cuda::check(cudaMemcpy(counters_.data(), init, sizeof init, cudaMemcpyHostToDevice), "scan reset");
    if (n) cuda::scan_kernel<<<cuda::blocks_for(n, 256), 256>>>(n, bad, flag, counters_.data());
    cuda::check(cudaGetLastError(), "scan");
    unsigned found[2];
    cuda::check(cudaMemcpy(found, counters_.data(), sizeof found, cudaMemcpyDeviceToHost), "scan result");
    return {found[0], found[1]};
  }

  void configure_cells(const Vec3d& min, const Vec3d& max, double support, int dim, int divisor,
                       const PeriodicBox& periodic);
  void sort(const Array<Vec3d>& pos, std::uint32_t n, Array<std::uint32_t>& order) { cells_.build(pos.data(), n, order); }
  NeighbourCells cells() const { return {cells_.geometry(), cells_.span(), cells_.cell_begin()}; }
  std::size_t cell_bytes() const;

  template <class Terms>
  StepMaxima forces(const Terms& t, const ParticleView& in) {
    cuda::check(cudaMemsetAsync(counters_.data(), 0, 4 * sizeof(unsigned)), "maxima reset");
    if (in.n) cuda::forces_kernel<Terms><<<cuda::blocks_for(in.n), cuda::kThreads>>>(t, cells(), in, counters_.data());
    cuda::check(cudaGetLastError(), "force kernel");
    unsigned m[4];
    cuda::check(cudaMemcpy(m, counters_.data(), sizeof m, cudaMemcpyDeviceToHost), "step maxima");
    return {double(bits_to_float(m[0])), double(bits_to_float(m[1])), double(bits_to_float(m[2])),
            double(bits_to_float(m[3]))};
  }

  template <class Kernel>
  void surface_pass(const Kernel& w, const SurfaceParams& p, const ParticleView& in, Array<SurfaceState>& classified,
                    Array<std::uint8_t>& scanned, Array<SurfaceState>& state) {
    if (in.n == 0) return;
    const NeighbourCells nc = cells();
    const unsigned grid = cuda::blocks_for(in.n);
    cuda::surface_classify_kernel<<<grid, cuda::kThreads>>>(w, p, nc, in, classified.data());
    cuda::surface_scan_kernel<<<grid, cuda::kThreads>>>(p, nc, in, classified.data(), scanned.data());
    cuda::surface_smooth_kernel<<<grid, cuda::kThreads>>>(w, p, nc, in, classified.data(), scanned.data(), state.data());
    cuda::check(cudaGetLastError(), "free-surface pass");
  }

  void gauge_sums(const std::vector<GaugeProbe>& probes, const ProbeContext& c, const Vec3d* pos, const Vec3f* vel,
                  const real* rho, const std::uint8_t* type, std::uint32_t n, std::vector<double>& sums);

  void synchronize() const { cuda::check(cudaDeviceSynchronize(), "synchronize"); }
  // Throws std::runtime_error (how much is needed and free) when `bytes` of particle arrays cannot fit the GPU.
  void check_capacity(std::size_t bytes, std::size_t particles) const;

 private:
  static float bits_to_float(unsigned u);
  void use_probes(const std::vector<GaugeProbe>& probes);
  void sort_probe_lists(const std::vector<unsigned>& counts, std::uint32_t n);

  int gpu_ = 0;
  std::string device_name_;
  cuda::GpuCellList cells_;
  Array<unsigned> counters_;
  // Gauges: the probes, their first samples, the per-probe particle lists and counts, the sums that come back.
  Array<GaugeProbe> probes_;
  Array<std::uint32_t> probe_first_, probe_lists_, probe_sorted_;
  Array<unsigned char> probe_sort_temp_;
  Array<unsigned> probe_counts_;
  Array<double> probe_sums_;
  std::vector<GaugeProbe> probe_host_;  // what probes_ holds
  std::vector<unsigned> probe_counts_host_;
  std::uint32_t probe_samples_ = 0;
  std::size_t probe_capacity_ = 1024;
};

}  // namespace shoal
