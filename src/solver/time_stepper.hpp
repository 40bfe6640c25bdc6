// One time step of the run: the integrator the case chose (Symplectic: interaction, predictor, interaction,
// corrector; Verlet: interaction and a Verlet or, every VerletSteps-th step, an Euler step), the damping zones,
// and the next time step from the CFL limits (or DtFixed), floored at DtMin.
#pragma once
#include "backends/backend.hpp"
#include "model/setup.hpp"
#include "solver/simulation.hpp"

namespace shoal {

// Where the run is: what a checkpoint keeps of the time loop.
struct RunClock {
  double t = 0;
  long step = 0;
  double dt_next = 0;      // Symplectic: the step chosen at the end of the last one
  int verlet_counter = 0;  // Verlet: steps since the last Euler step
};

class TimeStepper {
 public:
  explicit TimeStepper(const SimulationSetup& s) : f_(s.formulation), c_(s.constants) {}
  // Advances the backend by one step from clock.t and the clock with it, and counts the step in the summary
  // (dt_min, dt_max, dt_min_hits); returns the step taken. Throws PhysicsError when the CFL limit is not finite.
  double advance(Backend& backend, RunClock& clock, RunSummary& stats) const;

 private:
  double choose_dt(double dt_cfl, RunSummary& stats) const;
  Formulation f_;
  Constants c_;
};

}  // namespace shoal
