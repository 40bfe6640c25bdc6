// The particle arrays one interaction reads and writes, in cell-sorted order (raw pointers so that the
// loops carry no container overhead; the CPU backend owns the memory).
#pragma once
#include <cstdint>

#include "shoal/core/vec.hpp"
#include "shoal/physics/free_surface.hpp"
#include "shoal/physics/shifting.hpp"
#include "shoal/physics/time_step.hpp"

namespace shoal {

struct InteractionInput {
  std::uint32_t n = 0;
  const Vec3d* pos = nullptr;
  const Vec3f* vel = nullptr;
  const real* rho = nullptr;
  const real* press = nullptr;
  const real* inv_rho = nullptr;  // 1/rho, computed with the pressure (saves two divisions per pair)
  const std::uint8_t* type = nullptr;
  const real* psi = nullptr;  // divergence cleaning's psi, only when it is on
  // Advanced shifting's displacement of this step (walls: zero) and 1/dt, which turns it into the shifting
  // velocity; only when the ALE terms are on.
  const Vec3f* shift_disp = nullptr;
  real inv_dt = 0;
  const SurfaceState* surface = nullptr;  // the free-surface state, only with non-conservative pressure
};

struct InteractionOutput {
  Vec3f* ace = nullptr;  // SPH acceleration, without gravity
  real* drho = nullptr;  // d rho / dt
  ShiftAccum* shift = nullptr;  // only when shifting is on
  real* dpsi = nullptr;         // d psi / dt, only when divergence cleaning is on
};

}  // namespace shoal
