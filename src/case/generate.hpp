// Particle generation from the geometry of a case: lattice fill of fluid boxes, layers of boundary
// particles for tanks and solid boxes. Deterministic order: boundaries first (in the order written),
// then fluid; ids are that order.
#pragma once
#include "case/case_spec.hpp"
#include "model/particles.hpp"
#include "model/setup.hpp"

namespace shoal {

// Number of lattice points along one axis of a box of length `length` (points at (i + 1/2) dp).
long lattice_count(double length, double dp);

Particles generate_particles(const CaseSpec& spec, const Constants& constants);

struct TaylorGreenState {
  Vec3d velocity;
  double pressure = 0, rho = 0;
};
// The Taylor-Green field of a fluid box (FluidSpec::Field::TaylorGreen) at t = 0 at point p.
TaylorGreenState taylor_green_state(const FluidSpec& f, const Constants& c, const Vec3d& p);

}  // namespace shoal

namespace shoal {
// Upper estimate of the particle count before generating (for the memory check).
double estimate_particle_count(const CaseSpec& spec, double dp);
}  // namespace shoal
