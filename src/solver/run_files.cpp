#include "solver/run_files.hpp"

#include <cmath>

#include "solver/restart.hpp"
#include "solver/run_report.hpp"

namespace shoal {

RunFiles::RunFiles(const Simulation& sim, const RunOptions& opt)
    : sim_(sim), opt_(opt), files_(!opt.out_dir.empty() && !opt.follower), ck_path_(checkpoint_path(opt.out_dir)) {
  if (files_) {
    writer_ = std::make_unique<ParticleWriter>(opt.out_dir);
    log_ = Log(opt.out_dir + "/log.txt", opt.quiet, opt.out_dir + "/progress.txt");
  } else {
    log_ = Log("", true);
  }
}

void RunFiles::begin(const Checkpoint* resume) {
  const std::string dir = files_ ? opt_.out_dir : "";
  const double resume_time = resume ? resume->time : -1;
  gauges_ = std::make_unique<GaugeRecorder>(sim_.spec().gauges, sim_.setup().constants, dir, resume_time,
                                            resume ? resume->gauge_next : 0);
  diagnostics_ = std::make_unique<DiagnosticsRecorder>(sim_.spec(), sim_.setup(), dir, resume_time,
                                                       resume ? resume->diagnostics : DiagnosticsSummary{});
  if (resume && writer_) writer_->resume(resume->frames);
}

void RunFiles::sample_gauges(Backend& b, double t) {
  if (!gauges_->due(t)) return;
  b.gauge_sums(gauges_->probes(), gauges_->context(), gauge_sums_);
  gauges_->record(t, gauge_sums_);
}

void RunFiles::record_diagnostics(double t, long step, const Particles& current, RunSummary& s) {
  diagnostics_->record(t, step, current, s.excluded_density, s.excluded_position);
  s.diagnostics = diagnostics_->summary();
}

void RunFiles::save_checkpoint(const Particles& current, const Moment& m, const RunSummary& s,
                               const std::vector<ExcludedParticle>& excluded) {
  Checkpoint ck;
  ck.time = m.clock.t; ck.step = m.clock.step; ck.next_out = m.next_out; ck.time_out = sim_.setup().run.time_out;
  ck.gauge_next = gauges_->next_time(); ck.dt_next = m.clock.dt_next;
  ck.wall_s = m.wall(); ck.dt_min = std::isfinite(s.dt_min) ? s.dt_min : 0; ck.dt_max = s.dt_max;
  ck.dt_min_hits = s.dt_min_hits;
  ck.particles_initial = s.particles_initial; ck.fluid_initial = s.fluid_initial;
  ck.excluded_density = s.excluded_density; ck.excluded_position = s.excluded_position;
  ck.restarts = s.restarts;
  ck.diagnostics = s.diagnostics;
  ck.frames = writer_->frame_list();
  ck.excluded = excluded;
  ck.params = physics_parameters(sim_.spec().params);
  ck.absorption = sim_.absorption_states();
  write_checkpoint(ck_path_, ck, current);
}

void RunFiles::output(Backend& b, Particles& current, const Moment& m, RunSummary& s,
                      const std::vector<ExcludedParticle>& excluded) {
  if (opt_.out_dir.empty() && !opt_.output_without_files) return;
  const double t = m.clock.t;
  const long step = m.clock.step;
  last_written = step;
  b.download(current);  // (collective in a decomposed run: every rank takes part, rank 0 gets the particles)
  if (opt_.follower) return;
  record_diagnostics(t, step, current, s);
  if (opt_.on_output) opt_.on_output(t, step, current);
  if (!files_) return;
  writer_->write(current, sim_.setup().constants, t, step);
  s.outputs = writer_->frames();
  s.steps = step;
  s.time = t;
  s.wall_s = m.wall();
  write_excluded_csv(opt_.out_dir + "/excluded.csv", excluded);
  write_run_json(opt_.out_dir + "/run.json", sim_, s);
  save_checkpoint(current, m, s, excluded);
}

void RunFiles::finish(const Particles& current, const Moment& m, RunSummary& s,
                      const std::vector<ExcludedParticle>& excluded, bool output_failed) {
  const long step = m.clock.step;
  if (opt_.follower) return;
  if (output_failed) {
    try { write_run_json(opt_.out_dir + "/run.json", sim_, s); } catch (const std::exception&) {}
  } else if ((files_ || opt_.output_without_files) && last_written != step) {
    record_diagnostics(m.clock.t, step, current, s);
  }
  if (!files_ || output_failed) return;
  if (last_written != step) {
    writer_->write(current, sim_.setup().constants, m.clock.t, step);
    if (s.status == "failed")
      log_.line("the state before the failing step is the last output step; excluded.csv and run.json say what happened");
  }
  s.outputs = writer_->frames();
  write_excluded_csv(opt_.out_dir + "/excluded.csv", excluded);
  write_run_json(opt_.out_dir + "/run.json", sim_, s);
  // A failed run keeps the checkpoint of its last good output step (restarting at the failure would fail again).
  if (s.status != "failed") save_checkpoint(current, m, s, excluded);
}

}  // namespace shoal
