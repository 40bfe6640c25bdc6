// Device compilation of the physics term headers: a brute-force (all pairs) force evaluation on the
// GPU that calls exactly the SHOAL_HD functions the CPU loop calls. It is the seed of the CUDA backend
// (issue "CUDA backend") and, until that lands, the proof that every term header is device-clean
// (CI compiles it with warnings as errors).
#include "shoal/physics/continuity.hpp"
#include "shoal/physics/density_diffusion.hpp"
#include "shoal/physics/eos.hpp"
#include "shoal/physics/integrators.hpp"
#include "shoal/physics/kernels.hpp"
#include "shoal/physics/pressure_gradient.hpp"
#include "shoal/physics/viscosity.hpp"

namespace shoal {

template <class Kernel, class Viscosity, class Diffusion>
__global__ void all_pairs_forces(int n, const Vec3f* pos, const Vec3f* vel, const real* rho, const unsigned char* wall,
                                 Kernel kernel, Viscosity visco, Diffusion diffusion, TaitEos eos, real support2,
                                 real eta2, real mass, Vec3f* ace, real* drho) {
  const int a = blockIdx.x * blockDim.x + threadIdx.x;
  if (a >= n) return;
  Vec3f acc;
  real div = 0;
  DiffusionAccum diff;
  const real p_a = eos.pressure(rho[a]);
  for (int b = 0; b < n; ++b) {
    const Vec3f r = pos[a] - pos[b];
    const real r2 = norm2(r);
    if (r2 > support2 || r2 < real(1e-18)) continue;
    const Vec3f grad_w = r * kernel.grad_factor(sqrtf(r2));
    const Vec3f vel_ab = vel[a] - vel[b];
    const real volume_b = mass / rho[b];
    div += continuity::pair(volume_b, vel_ab, grad_w);
    acc -= grad_w * (mass * pressure_gradient::symmetric_coef(p_a, eos.pressure(rho[b]), real(1) / rho[a], real(1) / rho[b]));
    acc += visco.pair(r, real(1) / (r2 + eta2), vel_ab, rho[a], rho[b], mass, grad_w, wall[b] != 0);
    diffusion.pair(diff, rho[a], rho[b], volume_b, dot(r, grad_w) / (r2 + eta2), r.z, real(0), wall[b] != 0);
  }
  ace[a] = acc;
  drho[a] = rho[a] * div + diffusion_result(diff);
}

template __global__ void all_pairs_forces<WendlandC2, ArtificialViscosity, Fourtakas2019>(
    int, const Vec3f*, const Vec3f*, const real*, const unsigned char*, WendlandC2, ArtificialViscosity, Fourtakas2019,
    TaitEos, real, real, real, Vec3f*, real*);
template __global__ void all_pairs_forces<CubicSpline, LaminarViscosity, MolteniColagrossi2009>(
    int, const Vec3f*, const Vec3f*, const real*, const unsigned char*, CubicSpline, LaminarViscosity,
    MolteniColagrossi2009, TaitEos, real, real, real, Vec3f*, real*);
template __global__ void all_pairs_forces<WendlandC2, ArtificialViscosity, NoDiffusion>(
    int, const Vec3f*, const Vec3f*, const real*, const unsigned char*, WendlandC2, ArtificialViscosity, NoDiffusion,
    TaitEos, real, real, real, Vec3f*, real*);

__global__ void symplectic_stage(int n, integrate::FluidState* s, const Vec3f* ace, const real* drho, Vec3f g, real dt) {
  const int i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i < n) s[i] = integrate::symplectic_predictor(s[i], ace[i], drho[i], g, dt);
}

}  // namespace shoal
