#include "backends/cuda/kernels.cuh"

namespace shoal::cuda {

__global__ void eos_kernel(std::uint32_t n, const real* rho, TaitEos eos, real* press, real* inv_rho) {
  const std::uint32_t i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i >= n) return;
  press[i] = eos.pressure(rho[i]);
  inv_rho[i] = real(1) / rho[i];
}

__global__ void predictor_kernel(std::uint32_t n, const std::uint8_t* type, Vec3d* pos, Vec3f* vel, real* rho,
                                 const Vec3f* ace, const real* drho, stage::Params p) {
  const std::uint32_t i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i < n) stage::predictor(type[i], pos[i], vel[i], rho[i], ace[i], drho[i], p);
}

__global__ void corrector_kernel(std::uint32_t n, const std::uint8_t* type, const Vec3d* pos0, const Vec3f* vel0,
                                 const real* rho0, Vec3d* pos, Vec3f* vel, real* rho, const Vec3f* ace, const real* drho,
                                 const ShiftAccum* shift, ShiftLaw law, const Vec3f* advanced, stage::Params p) {
  const std::uint32_t i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i < n)
    stage::corrector(type[i], pos0[i], vel0[i], rho0[i], pos[i], vel[i], rho[i], ace[i], drho[i],
                     shift ? shift + i : nullptr, law, advanced ? advanced + i : nullptr, p);
}

__global__ void psi_predictor_kernel(std::uint32_t n, const std::uint8_t* type, real* psi, const real* dpsi, real dt) {
  const std::uint32_t i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i < n) stage::psi_predictor(type[i], psi[i], dpsi[i], dt);
}

__global__ void psi_corrector_kernel(std::uint32_t n, const std::uint8_t* type, const real* psi0, real* psi,
                                     const real* dpsi, real dt) {
  const std::uint32_t i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i < n) stage::psi_corrector(type[i], psi0[i], psi[i], dpsi[i], dt);
}

__global__ void verlet_kernel(std::uint32_t n, const std::uint8_t* type, Vec3d* pos, Vec3f* vel, real* rho,
                              Vec3d* pos_prev, Vec3f* vel_prev, real* rho_prev, const Vec3f* ace, const real* drho,
                              const ShiftAccum* shift, ShiftLaw law, stage::Params p, bool euler) {
  const std::uint32_t i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i < n)
    stage::verlet(type[i], pos[i], vel[i], rho[i], pos_prev[i], vel_prev[i], rho_prev[i], ace[i], drho[i],
                  shift ? shift + i : nullptr, law, p, euler);
}

__global__ void surface_scan_kernel(SurfaceParams p, NeighbourCells cells, InteractionInput in,
                                    const SurfaceState* classified, std::uint8_t* type) {
  const std::uint32_t a = blockIdx.x * blockDim.x + threadIdx.x;
  if (a < in.n) type[a] = surface_scan(p, cells, in, classified, a);
}

__global__ void scan_invalid_kernel(std::uint32_t n, const std::uint8_t* type, const Vec3d* pos, const Vec3f* vel,
                                    const real* rho, stage::Limits limits, unsigned* counters) {
  const std::uint32_t i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i >= n) return;
  if (!stage::finite_state(pos[i], vel[i], rho[i])) atomicMin(counters, i);
  else if (type[i] == kFluid && limits.outside(pos[i], rho[i])) atomicAdd(counters + 1, 1u);
}

__global__ void move_bodies_kernel(std::uint32_t n, const std::uint8_t* body, const Vec3d* origin, const Vec3d* disp,
                                   const Vec3d* body_vel, Vec3d* pos, Vec3f* vel) {
  const std::uint32_t i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i >= n) return;
  const int b = body[i];
  if (b == 0) return;
  pos[i] = origin[i] + disp[b - 1];
  vel[i] = Vec3f(body_vel[b - 1]);
}

__global__ void damping_kernel(std::uint32_t n, const std::uint8_t* type, const Vec3d* pos, Vec3f* vel,
                               const DampingZone* zones, int zone_count, double dt) {
  const std::uint32_t i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i >= n || type[i] != kFluid) return;
  Vec3f v = vel[i];
  for (int z = 0; z < zone_count; ++z) v = zones[z].damp(pos[i], v, dt);
  vel[i] = v;
}

__global__ void probe_select_kernel(std::uint32_t n, const std::uint8_t* type, const Vec3d* pos, const GaugeProbe* probes,
                                    int probe_count, ProbeContext c, unsigned* counts, std::uint32_t* lists,
                                    unsigned capacity) {
  const std::uint32_t i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i >= n || type[i] != kFluid) return;
  for (int p = 0; p < probe_count; ++p)
    if (probe_selects(probes[p], c, pos[i])) {
      const unsigned slot = atomicAdd(counts + p, 1u);
      if (slot < capacity) lists[std::size_t(p) * capacity + slot] = i;
    }
}

__global__ void probe_sum_kernel(const GaugeProbe* probes, int probe_count, const std::uint32_t* first, ProbeContext c,
                                 const unsigned* counts, const std::uint32_t* lists, unsigned capacity, const Vec3d* pos,
                                 const Vec3f* vel, const real* rho, double* sums) {
  const std::uint32_t j = blockIdx.x * blockDim.x + threadIdx.x;
  if (j >= first[probe_count]) return;
  int p = 0;
  while (j >= first[p + 1]) ++p;
  const GaugeProbe g = probes[p];
  const int k = int(j - first[p]);
  double s[kProbeSums];
  probe_start(g, s);
  const std::uint32_t* list = lists + std::size_t(p) * capacity;
  for (unsigned q = 0; q < counts[p]; ++q) {
    const std::uint32_t i = list[q];
    probe_add(g, k, c, pos[i], vel[i], rho[i], s);
  }
  for (int m = 0; m < kProbeSums; ++m) sums[std::size_t(j) * kProbeSums + m] = s[m];
}

}  // namespace shoal::cuda
