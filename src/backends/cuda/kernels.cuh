// The CUDA kernels of the backend: one thread per particle, each calling the shared per-particle
// functions (backends/common/) — the physics is the same code as on the CPU.
#pragma once
#include <cstdint>

#include "backends/common/free_surface_particle.hpp"
#include "backends/common/particle_interaction.hpp"
#include "backends/common/particle_stages.hpp"
#include "backends/common/particle_view.hpp"
#include "measure/gauge_probe.hpp"
#include "neighbours/grid_geometry.hpp"
#include "shoal/physics/damping.hpp"
#include "shoal/physics/eos.hpp"
#include "shoal/physics/shifting_advanced.hpp"

namespace shoal::cuda {

constexpr unsigned kThreads = 128;
inline unsigned blocks_for(std::size_t n, unsigned threads = kThreads) { return unsigned((n + threads - 1) / threads); }

// Maxima of non-negative floats: the bit patterns order like the values.
__device__ inline void warp_max_to(unsigned* target, float v) {
  for (int offset = 16; offset > 0; offset /= 2) v = fmaxf(v, __shfl_down_sync(0xffffffffu, v, offset));
  if ((threadIdx.x & 31u) == 0) atomicMax(target, __float_as_uint(v));
}

struct DeviceGrid {
  GridGeometry geo;
  int span = 1;
  const std::uint32_t* begin = nullptr;
};

template <class Terms>
__global__ void __launch_bounds__(kThreads) forces_kernel(Terms t, DeviceGrid grid, InteractionInput in,
                                                          InteractionOutput out, unsigned* maxima) {
  const std::uint32_t a = blockIdx.x * blockDim.x + threadIdx.x;
  PairResult r;
  if (a < in.n) r = interact_particle(t, grid.geo, grid.span, grid.begin, in, out, a);
  warp_max_to(maxima + 0, r.ace_norm);
  warp_max_to(maxima + 1, r.vel_norm);
  warp_max_to(maxima + 2, r.visc_dt);
  if constexpr (Terms::CleaningType::active) warp_max_to(maxima + 3, r.clean_speed);
}

// Divergence cleaning's psi through the Symplectic stages (fluid only; walls keep 0).
__global__ void psi_predictor_kernel(std::uint32_t n, const std::uint8_t* type, real* psi, const real* dpsi, real dt);
__global__ void psi_corrector_kernel(std::uint32_t n, const std::uint8_t* type, const real* psi0, real* psi,
                                     const real* dpsi, real dt);

__global__ void eos_kernel(std::uint32_t n, const real* rho, TaitEos eos, real* press, real* inv_rho);

__global__ void predictor_kernel(std::uint32_t n, const std::uint8_t* type, Vec3d* pos, Vec3f* vel, real* rho,
                                 const Vec3f* ace, const real* drho, stage::Params p);

__global__ void corrector_kernel(std::uint32_t n, const std::uint8_t* type, const Vec3d* pos0, const Vec3f* vel0,
                                 const real* rho0, Vec3d* pos, Vec3f* vel, real* rho, const Vec3f* ace, const real* drho,
                                 const ShiftAccum* shift, ShiftLaw law, const Vec3f* advanced, stage::Params p);

__global__ void verlet_kernel(std::uint32_t n, const std::uint8_t* type, Vec3d* pos, Vec3f* vel, real* rho,
                              Vec3d* pos_prev, Vec3f* vel_prev, real* rho_prev, const Vec3f* ace, const real* drho,
                              const ShiftAccum* shift, ShiftLaw law, stage::Params p, bool euler);

// counters[0] = first index with a non-finite state (atomicMin), counters[1] = fluid particles outside limits.
__global__ void scan_invalid_kernel(std::uint32_t n, const std::uint8_t* type, const Vec3d* pos, const Vec3f* vel,
                                    const real* rho, stage::Limits limits, unsigned* counters);

__global__ void move_bodies_kernel(std::uint32_t n, const std::uint8_t* body, const Vec3d* origin, const Vec3d* disp,
                                   const Vec3d* body_vel, Vec3d* pos, Vec3f* vel);

__global__ void damping_kernel(std::uint32_t n, const std::uint8_t* type, const Vec3d* pos, Vec3f* vel,
                               const DampingZone* zones, int zone_count, double dt);

// The free-surface pass of advanced shifting (backends/common/free_surface_particle.hpp), one kernel per gather.
template <class Kernel>
__global__ void surface_classify_kernel(Kernel w, SurfaceParams p, NeighbourCells cells, InteractionInput in,
                                        SurfaceState* classified) {
  const std::uint32_t a = blockIdx.x * blockDim.x + threadIdx.x;
  if (a < in.n) classified[a] = surface_classify(w, p, cells, in, a);
}

__global__ void surface_scan_kernel(SurfaceParams p, NeighbourCells cells, InteractionInput in,
                                    const SurfaceState* classified, std::uint8_t* type);

template <class Kernel>
__global__ void surface_smooth_kernel(Kernel w, SurfaceParams p, NeighbourCells cells, InteractionInput in,
                                      const SurfaceState* classified, const std::uint8_t* type, SurfaceState* state,
                                      AdvancedShiftLaw law, Vec3f* shift) {
  const std::uint32_t a = blockIdx.x * blockDim.x + threadIdx.x;
  if (a >= in.n) return;
  const SurfaceState s = surface_smooth(w, p, cells, in, classified, type, a);
  state[a] = s;
  shift[a] = in.type[a] == kFluid ? law.displacement(s) : Vec3f();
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

template <class T>
__global__ void gather_kernel(const T* src, T* dst, const std::uint32_t* order, std::uint32_t n) {
  const std::uint32_t i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i < n) dst[i] = src[order[i]];
}

}  // namespace shoal::cuda
