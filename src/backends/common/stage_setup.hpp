// Host-side construction of the per-particle stage parameters from a SimulationSetup (both backends).
#pragma once
#include "backends/common/free_surface_particle.hpp"
#include "backends/common/mdbc_particle.hpp"
#include "backends/common/particle_stages.hpp"
#include "shoal/physics/shifting_advanced.hpp"
#include "model/setup.hpp"

namespace shoal {

inline ShiftLaw make_shift_law(const SimulationSetup& s) {
  ShiftLaw law;
  law.coef = real(s.formulation.shift_coef);
  law.lind = s.formulation.shift_lind;
  law.h = real(s.constants.h);
  law.tfs = real(s.formulation.shift_tfs);
  law.dim = real(s.constants.dim);
  law.max_step = real(0.1 * s.constants.dp);
  return law;
}

inline AdvancedShiftLaw make_advanced_shift_law(const SimulationSetup& s) {
  AdvancedShiftLaw law;
  law.coef = real(s.formulation.shift_adv_coef);
  law.h = real(s.constants.h);
  law.max_step = real(0.1 * s.constants.dp);
  law.two_d = s.constants.dim == 2;
  return law;
}

inline SurfaceParams make_surface_params(const SimulationSetup& s) {
  SurfaceParams p;
  const Constants& c = s.constants;
  p.h = real(c.h);
  p.support2 = real(c.support() * c.support());
  p.mass_fluid = real(c.mass_fluid);
  p.mass_bound = real(c.mass_bound);
  p.two_d = c.dim == 2;
  p.thresholds = SurfaceThresholds::for_dim(c.dim);
  return p;
}

inline MdbcParams make_mdbc_params(const SimulationSetup& s) {
  MdbcParams p;
  const Constants& c = s.constants;
  p.support2 = real(c.support() * c.support());
  p.mass_fluid = real(c.mass_fluid);
  p.law.rho0 = real(c.rho0);
  p.slip = SlipMode(s.formulation.slip_mode);
  p.law.two_d = c.dim == 2;
  return p;
}

inline SlipPairParams make_slip_pair_params(const SimulationSetup& s) {
  SlipPairParams p;
  const Constants& c = s.constants;
  p.support2 = real(c.support() * c.support());
  p.eta2 = real(c.eta2());
  p.mass_bound = real(c.mass_bound);
  p.two_d = c.dim == 2;
  return p;
}

inline stage::Limits make_limits(const SimulationSetup& s, const Vec3d& domain_min, const Vec3d& domain_max) {
  stage::Limits l;
  l.rho_min = real(s.formulation.rho_out_min);
  l.rho_max = real(s.formulation.rho_out_max);
  l.min = domain_min;
  l.max = domain_max;
  l.two_d = s.constants.dim == 2;
  return l;
}

inline stage::Params make_stage_params(const SimulationSetup& s, double dt) {
  stage::Params p;
  p.dt = real(dt);
  p.rho0 = real(s.constants.rho0);
  p.gravity = Vec3f(s.constants.gravity);
  p.periodic = s.constants.periodic;
  return p;
}

}  // namespace shoal
