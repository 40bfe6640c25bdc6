// Per-particle updates of the integration stages, shared by the CPU loops and the CUDA kernels: which
// particles move, where shifting enters, how walls are treated. The formulas themselves live in
// shoal/physics/integrators.hpp and shoal/physics/shifting.hpp.
#pragma once
#include <cmath>
#include <cstdint>

#include "shoal/core/periodic_box.hpp"
#include "shoal/physics/divergence_cleaning.hpp"
#include "shoal/physics/integrators.hpp"
#include "shoal/physics/shifting.hpp"
#include "model/particles.hpp"

namespace shoal::stage {

struct Params {
  real dt = 0, rho0 = 1000;
  Vec3f gravity;
  PeriodicBox periodic;  // fluid that leaves through a periodic side re-enters at the other
};

// Symplectic predictor t^n -> t^{n+1/2}: fluid moves; dynamic walls integrate their density only.
SHOAL_HD inline void predictor(std::uint8_t type, Vec3d& pos, Vec3f& vel, real& rho, const Vec3f& ace, real drho,
                               const Params& p) {
  if (type == kFluid) {
    const auto s = integrate::symplectic_predictor({pos, vel, rho}, ace, drho, p.gravity, p.dt);
    pos = p.periodic.wrap(s.pos); vel = s.vel; rho = s.rho;
  } else {
    rho = integrate::clamp_wall_density(rho + real(0.5) * p.dt * drho, p.rho0);
  }
}

// Symplectic corrector from the saved t^n state (pos0, vel0, rho0) with the t^{n+1/2} interaction; standard
// shifting (shift != nullptr) is added here with the predicted velocity and the full step (as DualSPHysics),
// advanced shifting as the displacement computed at the predictor (advanced != nullptr).
SHOAL_HD inline void corrector(std::uint8_t type, const Vec3d& pos0, const Vec3f& vel0, real rho0, Vec3d& pos, Vec3f& vel,
                               real& rho, const Vec3f& ace, real drho, const ShiftAccum* shift, const ShiftLaw& law,
                               const Vec3f* advanced, const Params& p) {
  if (type == kFluid) {
    Vec3f ds = shift ? law.displacement(*shift, norm(vel), p.dt) : Vec3f();
    if (advanced) ds += *advanced;
    const auto s = integrate::symplectic_corrector({pos0, vel0, rho0}, ace, drho, rho, p.gravity, p.dt);
    pos = p.periodic.wrap(s.pos + Vec3d(ds)); vel = s.vel; rho = s.rho;
  } else {
    rho = integrate::clamp_wall_density(integrate::symplectic_density(rho0, rho, drho, p.dt), p.rho0);
  }
}

// Verlet step: (prev, cur) -> (cur, next); the prev arrays receive the current state.
SHOAL_HD inline void verlet(std::uint8_t type, Vec3d& pos, Vec3f& vel, real& rho, Vec3d& pos_prev, Vec3f& vel_prev,
                            real& rho_prev, const Vec3f& ace, real drho, const ShiftAccum* shift, const ShiftLaw& law,
                            const Params& p, bool euler) {
  const integrate::FluidState prev{pos, vel_prev, rho_prev};
  const integrate::FluidState cur{pos, vel, rho};
  pos_prev = pos; vel_prev = vel; rho_prev = rho;
  const auto s = integrate::verlet(prev, cur, ace, drho, p.gravity, p.dt, euler);
  if (type == kFluid) {
    const Vec3f ds = shift ? law.displacement(*shift, norm(cur.vel), p.dt) : Vec3f();
    pos = p.periodic.wrap(s.pos + Vec3d(ds)); vel = s.vel; rho = s.rho;
  } else {
    rho = integrate::clamp_wall_density(s.rho, p.rho0);
  }
}

// Divergence cleaning's psi (fluid only; walls have none) through the Symplectic stages.
SHOAL_HD inline void psi_predictor(std::uint8_t type, real& psi, real dpsi, real dt) {
  psi = type == kFluid ? integrate::psi_predictor(psi, dpsi, dt) : real(0);
}
SHOAL_HD inline void psi_corrector(std::uint8_t type, real psi0, real& psi, real dpsi, real dt) {
  psi = type == kFluid ? integrate::psi_corrector(psi0, dpsi, dt) : real(0);
}

// Limits a fluid particle must stay inside (RhopOutMin/Max and the domain box).
struct Limits {
  real rho_min = 700, rho_max = 1300;
  Vec3d min, max;
  bool two_d = true;

  SHOAL_HD bool density_out(real rho) const { return rho < rho_min || rho > rho_max; }
  SHOAL_HD bool outside(const Vec3d& q, real rho) const {
    return density_out(rho) || q.x < min.x || q.x > max.x || q.z < min.z || q.z > max.z ||
           (!two_d && (q.y < min.y || q.y > max.y));
  }
};

SHOAL_HD inline bool finite_state(const Vec3d& q, const Vec3f& v, real rho) {
  return std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z) && std::isfinite(v.x) && std::isfinite(v.y) &&
         std::isfinite(v.z) && std::isfinite(rho);
}

// The result of the scan for particles that cannot go on: the first index whose state is not finite (n if
// none) and how many of the others leave the limits.
struct InvalidScan {
  std::uint32_t first_bad = 0;
  std::uint32_t flagged = 0;
};

}  // namespace shoal::stage
