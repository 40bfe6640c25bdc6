// The CUDA kernels: one thread per particle, each calling the shared per-particle functions (backends/common/),
// so the physics is the same code as on the CPU. The force loop, the free-surface pass and the gauges have
// kernels of their own; every other stage is a lambda of the particle backend run by for_each_kernel.
#pragma once
#include <cstdint>

#include "backends/common/free_surface_particle.hpp"
#include "backends/common/particle_interaction.hpp"
#include "backends/common/particle_view.hpp"
#include "measure/gauge_probe.hpp"
#include "neighbours/grid_geometry.hpp"

namespace shoal::cuda {

constexpr unsigned kThreads = 128;
inline unsigned blocks_for(std::size_t n, unsigned threads = kThreads) { return unsigned((n + threads - 1) / threads); }

// Maxima of non-negative floats: the bit patterns order like the values.
__device__ inline void warp_max_to(unsigned* target, float v) {
  for (int offset = 16; offset > 0; offset /= 2) v = fmaxf(v, __shfl_down_sync(0xffffffffu, v, offset));
  if ((threadIdx.x & 31u) == 0) atomicMax(target, __float_as_uint(v));
}

template <class Terms>
__global__ void __launch_bounds__(kThreads) forces_kernel(Terms t, NeighbourCells cells, ParticleView in,
                                                          unsigned* maxima) {
  const std::uint32_t a = blockIdx.x * blockDim.x + threadIdx.x;
  PairResult r;
  if (a < in.n && !(in.halo && in.halo[a])) r = interact_particle(t, cells.geo, cells.span, cells.begin, in, a);
  warp_max_to(maxima + 0, r.ace_norm);
  warp_max_to(maxima + 1, r.vel_norm);
  warp_max_to(maxima + 2, r.visc_dt);
  if constexpr (Terms::template has<family::Cleaning>) warp_max_to(maxima + 3, r.clean_speed);
}

// f(i) for every i < n: the loops of the particle backend (backends/common/particle_backend.hpp).
template <class F>
__global__ void for_each_kernel(std::uint32_t n, F f) {
  const std::uint32_t i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i < n) f(i);
}

// counters[0] = the first i with bad(i) (atomicMin), counters[1] = how many of the others have flag(i).
template <class Bad, class Flag>
__global__ void scan_kernel(std::uint32_t n, Bad bad, Flag flag, unsigned* counters) {
  const std::uint32_t i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i >= n) return;
  if (bad(i)) atomicMin(counters, i);
  else if (flag(i)) atomicAdd(counters + 1, 1u);
}

// The free-surface pass of advanced shifting (backends/common/free_surface_particle.hpp), one kernel per gather.
template <class Kernel>
__global__ void surface_classify_kernel(Kernel w, SurfaceParams p, NeighbourCells cells, ParticleView in,
                                        SurfaceState* classified) {
  const std::uint32_t a = blockIdx.x * blockDim.x + threadIdx.x;
  if (a < in.n) classified[a] = surface_classify(w, p, cells, in, a);
}

__global__ void surface_scan_kernel(SurfaceParams p, NeighbourCells cells, ParticleView in,
                                    const SurfaceState* classified, std::uint8_t* type);

template <class Kernel>
__global__ void surface_smooth_kernel(Kernel w, SurfaceParams p, NeighbourCells cells, ParticleView in,
                                      const SurfaceState* classified, const std::uint8_t* type, SurfaceState* state) {
  const std::uint32_t a = blockIdx.x * blockDim.x + threadIdx.x;
  if (a < in.n) state[a] = surface_smooth(w, p, cells, in, classified, type, a);
}

// Gauges (measure/gauge_probe.hpp): each fluid particle puts its index on the list of every probe that selects it
// (counts[p] may exceed capacity: the caller then grows the lists and runs it again); then one thread per sample
// sums over its probe's list. first[p] is the index of probe p's first sample, first[probe_count] their total.
__global__ void probe_select_kernel(std::uint32_t n, const std::uint8_t* type, const Vec3d* pos, const GaugeProbe* probes,
                                    int probe_count, ProbeContext c, unsigned* counts, std::uint32_t* lists,
                                    unsigned capacity);
__global__ void probe_sum_kernel(const GaugeProbe* probes, int probe_count, const std::uint32_t* first, ProbeContext c,
                                 const unsigned* counts, const std::uint32_t* lists, unsigned capacity, const Vec3d* pos,
                                 const Vec3f* vel, const real* rho, double* sums);

}  // namespace shoal::cuda
