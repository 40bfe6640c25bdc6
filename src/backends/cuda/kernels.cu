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

}  // namespace shoal::cuda
