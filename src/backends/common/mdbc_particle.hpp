// mDBC's pre-interaction pass for one boundary particle, written once for both backends (the loop is the
// backend's parallel_for, backends/common/particle_backend.hpp): the fluid around the particle's ghost node gives
// its density, and under no-slip or free-slip its velocity (shoal/physics/mdbc.hpp). A moving block that turns
// (a flap) turns its particles' ghost offsets with it; a translating one keeps them.
#pragma once
#include <cmath>

#include "backends/common/free_surface_particle.hpp"
#include "shoal/physics/mdbc.hpp"
#include "shoal/physics/rigid_motion.hpp"

namespace shoal {

struct MdbcParams {
  real support2 = 0, mass_fluid = 0;
  MdbcLaw law;
  SlipMode slip = SlipMode::Vel0;
};


// The ghost offset g of a particle of a block at `pose` whose offset was g0 at t = 0.
SHOAL_HD inline Vec3f turned_offset(const RigidPose& p, const Vec3f& g0) {
  if (!p.rotates()) return g0;
  const Vec3d r(g0);
  const double c = std::cos(p.angle), s = std::sin(p.angle);
  return Vec3f(r * c + cross(p.axis, r) * s + p.axis * (dot(p.axis, r) * (1 - c)));
}

// The density of boundary particle a (its ghost offset g, already turned with its block) and, with kSlip, its
// velocity under the slip mode (v_m: the wall's motion at the particle).
template <bool kSlip, class Kernel>
SHOAL_HD inline real mdbc_wall(const Kernel& w, const MdbcParams& p, const NeighbourCells& cells,
                               const ParticleView& in, const Vec3f& g, std::uint32_t a, const Vec3d& v_m, Vec3f& vel) {
  MdbcSums sums;
  MdbcVelocitySums vsums;
  const Vec3d ghost = in.pos[a] + Vec3d(g);
  for_each_neighbour_row(cells.geo, cells.span, cells.begin, ghost,
                         [&](std::uint32_t first, std::uint32_t last, const Vec3d& shift) {
    const Vec3d pg = ghost + shift;
    for (std::uint32_t b = first; b < last; ++b) {
      if (in.type[b] != kFluid) continue;
      const Vec3f r(pg - in.pos[b]);
      const real r2 = norm2(r);
      if (r2 >= p.support2) continue;
      const real d = std::sqrt(r2);
      const real v = p.mass_fluid / in.rho[b], wv = w.w(d), f = d > 0 ? w.grad_factor(d) : real(0);
      add_mdbc_pair(sums, p.mass_fluid, v, r, wv, f);
      if constexpr (kSlip) add_mdbc_velocity(vsums, v, in.vel[b], r, wv, f);
    }
  });
  if constexpr (!kSlip) {
    vel = Vec3f(v_m);
    return p.law.density(sums, g * real(-1));
  } else {
    Vec3d u_g;
    const real rho = p.law.density_and_velocity(sums, vsums, g * real(-1), v_m, u_g);
    vel = slip_velocity(p.slip, u_g, v_m, g);
    return rho;
  }
}

// The constants a fluid-wall pair of the slip correction needs.
struct SlipPairParams {
  real support2 = 0, eta2 = 0, mass_bound = 0;
  bool two_d = true;
};

// The slip walls' correction of fluid particle a's viscous acceleration: the force loop saw each wall particle b
// with its motion's velocity v_b (continuity keeps it, as DualSPHysics); the viscous term should see its slip
// velocity s_b (slip_vel, from the pass above), so this adds visc(u_a - s_b) - visc(u_a - v_b) over the wall
// neighbours (visc: the run's viscosity law, its acceleration() of one pair).
template <class Kernel, class Viscosity>
SHOAL_HD inline Vec3f slip_viscosity_correction(const Kernel& w, const Viscosity& visc, const SlipPairParams& p,
                                                const NeighbourCells& cells, const ParticleView& in, std::uint32_t a) {
  Vec3f d;
  const Vec3d x = in.pos[a];
  const Vec3f u = in.vel[a];
  const real rho_a = in.rho[a];
  for_each_neighbour_row(cells.geo, cells.span, cells.begin, x,
                         [&](std::uint32_t first, std::uint32_t last, const Vec3d& shift) {
    const Vec3d xa = x + shift;
    for (std::uint32_t b = first; b < last; ++b) {
      if (in.type[b] == kFluid) continue;
      const Vec3f r(xa - in.pos[b]);
      const real r2 = norm2(r);
      if (r2 > p.support2 || r2 < real(1e-18)) continue;
      const real dist = std::sqrt(r2);
      const Vec3f grad_w = r * w.grad_factor(dist);
      const real inv = real(1) / (r2 + p.eta2);
      d += visc.acceleration(r, inv, u - in.slip_vel[b], rho_a, in.rho[b], p.mass_bound, grad_w, true) -
           visc.acceleration(r, inv, u - in.vel[b], rho_a, in.rho[b], p.mass_bound, grad_w, true);
    }
  });
  if (p.two_d) d.y = 0;
  return d;
}

}  // namespace shoal
