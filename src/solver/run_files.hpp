// What a run writes to its directory: the log, the particle frames, the gauges and diagnostics CSVs,
// excluded.csv, run.json and the checkpoint (and, for tests, the in-process on_output callback). Without a
// directory nothing is written, but the diagnostics are recorded and on_output is called when
// RunOptions::output_without_files asks for it.
#pragma once
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "backends/backend.hpp"
#include "measure/diagnostics.hpp"
#include "measure/gauges.hpp"
#include "model/particles.hpp"
#include "output/log.hpp"
#include "output/particle_writer.hpp"
#include "solver/checkpoint.hpp"
#include "solver/simulation.hpp"
#include "solver/time_stepper.hpp"

namespace shoal {

class RunFiles {
 public:
  // The frame writer and the log (before a checkpoint is read: a bad one is reported in the log).
  RunFiles(const Simulation& sim, const RunOptions& opt);
  Log& log() { return log_; }
  bool files() const { return files_; }
  const std::string& checkpoint_file() const { return ck_path_; }
  // The gauges and diagnostics recorders, from the start (resume null) or going on from a checkpoint.
  void begin(const Checkpoint* resume);
  double gauge_next() const { return gauges_->next_time(); }
  void sample_gauges(Backend& b, double t);

  // What the output times write, and what the checkpoint keeps of the time loop.
  struct Moment {
    const RunClock& clock;
    double next_out;
    std::function<double()> wall;  // seconds of wall time of the run so far
  };
  // At an output time: the particles from the backend, the diagnostics, on_output, the frame, excluded.csv,
  // run.json and the checkpoint.
  void output(Backend& b, Particles& current, const Moment& m, RunSummary& s,
              const std::vector<ExcludedParticle>& excluded);
  // At the end (the particles downloaded, the summary final): the last frame unless it was written,
  // excluded.csv, run.json and, unless the run failed, the checkpoint. output_failed: only run.json is tried.
  void finish(const Particles& current, const Moment& m, RunSummary& s, const std::vector<ExcludedParticle>& excluded,
              bool output_failed);
  long last_written = -1;  // the step of the last output (a checkpoint is always beside a frame of its step)

 private:
  void record_diagnostics(double t, long step, const Particles& current, RunSummary& s);
  void save_checkpoint(const Particles& current, const Moment& m, const RunSummary& s,
                       const std::vector<ExcludedParticle>& excluded);
  const Simulation& sim_;
  const RunOptions& opt_;
  bool files_;
  std::string ck_path_;
  std::unique_ptr<ParticleWriter> writer_;
  Log log_;
  std::unique_ptr<GaugeRecorder> gauges_;
  std::unique_ptr<DiagnosticsRecorder> diagnostics_;
  std::vector<double> gauge_sums_;
};

}  // namespace shoal
