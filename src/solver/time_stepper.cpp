#include "solver/time_stepper.hpp"

#include <algorithm>
#include <cmath>

#include "shoal/core/error.hpp"
#include "shoal/physics/time_step.hpp"

namespace shoal {

double TimeStepper::choose_dt(double dt_cfl, RunSummary& stats) const {
  if (f_.dt_fixed > 0) return f_.dt_fixed;
  if (!std::isfinite(dt_cfl)) throw PhysicsError("the time step is not finite (NaN velocity or acceleration)");
  if (dt_cfl < f_.dt_min) {
    ++stats.dt_min_hits;
    return f_.dt_min;
  }
  return dt_cfl;
}

double TimeStepper::advance(Backend& backend, RunClock& clock, RunSummary& stats) const {
  double dt;
  if (f_.step == StepAlgorithm::Symplectic) {
    dt = clock.dt_next;
    backend.begin_step(dt);
    const StepMaxima pre = backend.interact();
    backend.symplectic_predictor(dt);
    const StepMaxima cor = backend.interact();
    backend.symplectic_corrector(dt);
    clock.dt_next =
        choose_dt(std::min(cfl_time_step(pre, c_.h, c_.c0, f_.cfl), cfl_time_step(cor, c_.h, c_.c0, f_.cfl)), stats);
  } else {
    dt = choose_dt(cfl_time_step(backend.interact(), c_.h, c_.c0, f_.cfl), stats);
    const bool euler = ++clock.verlet_counter >= f_.verlet_steps;
    if (euler) clock.verlet_counter = 0;
    backend.verlet_step(dt, euler);
  }
  backend.apply_damping(dt);
  clock.t += dt;
  ++clock.step;
  stats.dt_min = std::min(stats.dt_min, dt);
  stats.dt_max = std::max(stats.dt_max, dt);
  return dt;
}

}  // namespace shoal
