// Restart files. RUN_DIR/checkpoint.bin is rewritten atomically at every output step and when a run ends,
// and holds what the time loop needs to go on from there (`shoal run CASE -o RUN_DIR --restart`): the
// particles (with divergence cleaning's psi), the time, step and next time step, the output and gauge
// clocks, the excluded particles, the run's counters so far and the physics parameters it ran with.
// Binary, little-endian, versioned; written and read on the same kind of machine (x86-64, aarch64).
#pragma once
#include <string>
#include <utility>
#include <vector>

#include "measure/diagnostics.hpp"
#include "output/particle_writer.hpp"
#include "backends/backend.hpp"
#include "model/particles.hpp"
#include "shoal/physics/wave_absorption.hpp"

namespace shoal {

struct Checkpoint {
  double time = 0;
  long step = 0;
  double next_out = 0;     // the next particle output time
  double time_out = 0;     // the TimeOut that next_out was counted with
  double gauge_next = 0;   // the next gauge sample time
  double dt_next = 0;      // Symplectic: the step chosen at the end of the last one
  // The run so far.
  double wall_s = 0, dt_min = 0, dt_max = 0;
  long dt_min_hits = 0;
  std::size_t particles_initial = 0, fluid_initial = 0;
  std::size_t excluded_density = 0, excluded_position = 0;
  int restarts = 0;  // how many times the run has been restarted before this checkpoint
  DiagnosticsSummary diagnostics;
  std::vector<FrameRecord> frames;
  std::vector<ExcludedParticle> excluded;
  // The physics parameters (key, text as given or defaulted); run-control keys are left out (restart_free_keys).
  std::vector<std::pair<std::string, std::string>> params;
  std::vector<AbsorptionState> absorption;  // per motion: active absorption's correction (version 4)
  Particles particles;
};

// Parameters that may differ between a run and its restart: they change how long it runs, how often it
// writes and where it computes, not the physics.
bool restart_free_key(const std::string& key);

std::string checkpoint_path(const std::string& run_dir);
// Throws std::runtime_error naming the path when it cannot be written. The second form writes `particles`
// in place of c.particles (the solver's own arrays, not a copy of them); both write atomically.
void write_checkpoint(const std::string& path, const Checkpoint& c);
void write_checkpoint(const std::string& path, const Checkpoint& c, const Particles& particles);
// Throws CaseError naming the path when the file is missing, truncated or not a Shoal checkpoint.
Checkpoint read_checkpoint(const std::string& path);

}  // namespace shoal
