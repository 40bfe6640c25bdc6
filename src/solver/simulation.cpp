#include "solver/simulation.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

#include "case/generate.hpp"
#include "measure/gauges.hpp"
#include "case/motion.hpp"
#include "solver/restart.hpp"
#include "output/log.hpp"
#include "solver/checkpoint.hpp"
#include "output/particle_writer.hpp"
#include "solver/run_report.hpp"
#include "shoal/core/error.hpp"

namespace shoal {

namespace {

constexpr double kBytesPerParticle = 160;  // all backend arrays plus host copies, rounded up

double physical_memory_bytes() {
  const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGE_SIZE);
  return pages > 0 && page > 0 ? double(pages) * double(page) : 0;
}

std::string format_duration(double s) {
  if (!std::isfinite(s) || s < 0) return "?";
  char buf[32];
  const long t = long(s + 0.5);
  if (t >= 3600) std::snprintf(buf, sizeof buf, "%ldh%02ldm", t / 3600, (t / 60) % 60);
  else if (t >= 60) std::snprintf(buf, sizeof buf, "%ldm%02lds", t / 60, t % 60);
  else std::snprintf(buf, sizeof buf, "%lds", t);
  return buf;
}

}  // namespace

Simulation::Simulation(CaseSpec spec) : spec_(std::move(spec)), setup_(make_setup(spec_)) {
  const Constants& c = setup_.constants;
  const double estimate = estimate_particle_count(spec_, c.dp);
  const BoxSpec& dom = spec_.geometry.domain;
  const Vec3d ext = dom.max - dom.min;
  const double cells = (ext.x / c.support() + 3) * (c.dim == 3 ? ext.y / c.support() + 3 : 1) *
                       (ext.z / c.support() + 3);
  memory_estimate_ = std::size_t(estimate * kBytesPerParticle + cells * 8);
  const double phys = physical_memory_bytes();
  if (phys > 0 && double(memory_estimate_) > 0.8 * phys) {
    std::ostringstream os;
    os.precision(3);
    os << "the case needs about " << memory_estimate_ / 1073741824.0 << " GiB (" << estimate
       << " particles) but this machine has " << phys / 1073741824.0 << " GiB";
    throw CaseError(spec_.file, 0, "parameter 'dp'", os.str(), "increase dp or shrink the geometry");
  }
  initial_ = generate_particles(spec_, c);
  if (initial_.count(kFluid) == 0) throw CaseError(spec_.file, 0, "<geometry>", "the geometry makes no fluid particles");

  // The cell grid covers the domain and every particle (walls may stand outside the domain).
  grid_min_ = dom.min;
  grid_max_ = dom.max;
  for (const auto& p : initial_.pos) {
    grid_min_ = Vec3d(std::min(grid_min_.x, p.x), std::min(grid_min_.y, p.y), std::min(grid_min_.z, p.z));
    grid_max_ = Vec3d(std::max(grid_max_.x, p.x), std::max(grid_max_.y, p.y), std::max(grid_max_.z, p.z));
  }
  const double margin = c.support();
  grid_min_ = grid_min_ - Vec3d(margin, c.dim == 3 ? margin : 0, margin);
  grid_max_ = grid_max_ + Vec3d(margin, c.dim == 3 ? margin : 0, margin);
  if (setup_.run.backend == BackendKind::Cuda) {
    try {
      backend_ = make_cuda_backend(setup_, grid_min_, grid_max_, dom.min, dom.max);
      backend_->check_capacity(initial_.size());
    } catch (const std::runtime_error& e) {
      throw CaseError(spec_.params.value("backend").origin, 0, "parameter 'backend'", e.what(),
                      cuda_backend_compiled() ? "use backend=cpu, a larger dp, or --gpu N for another card"
                                              : "use backend=cpu, or rebuild on a machine with nvcc (SHOAL_CUDA=ON)");
    }
  } else {
    backend_ = make_cpu_backend(setup_, grid_min_, grid_max_, dom.min, dom.max);
  }
  current_ = initial_;
}

Simulation::~Simulation() = default;

std::string Simulation::backend_name() const { return backend_->name(); }
TermNames Simulation::terms() const { return backend_->terms(); }

InteractionTimes Simulation::time_interaction(int repeats) {
  backend_->upload(initial_);
  backend_->time_interaction(1);  // warm-up: allocations, first launches
  return backend_->time_interaction(repeats);
}
std::size_t Simulation::backend_memory_bytes() const { return backend_->memory_bytes(); }

RunSummary Simulation::run(const RunOptions& opt) {
  using clock = std::chrono::steady_clock;
  const Formulation& f = setup_.formulation;
  const Constants& c = setup_.constants;
  const RunSettings& rs = setup_.run;
  const bool files = !opt.out_dir.empty();
  std::unique_ptr<ParticleWriter> writer;
  Log log;
  if (files) {
    writer = std::make_unique<ParticleWriter>(opt.out_dir);
    log = Log(opt.out_dir + "/log.txt", opt.quiet, opt.out_dir + "/progress.txt");
  } else {
    log = Log("", true);
  }
  const bool tty = isatty(STDERR_FILENO);

  RunSummary s;
  s.particles_initial = initial_.size();
  s.fluid_initial = initial_.count(kFluid);
  s.dt_min = std::numeric_limits<double>::infinity();
  s.status = "running";
  excluded_.clear();
  Checkpoint resume;
  const std::string ck_path = checkpoint_path(opt.out_dir);
  if (opt.restart) {
    if (!files) throw std::logic_error("a restart needs the run directory");
    resume = read_checkpoint(ck_path);
    check_restart_matches(resume, ck_path, spec_.params, initial_);
    excluded_ = resume.excluded;
    s.dt_min = resume.dt_min > 0 ? resume.dt_min : s.dt_min;
    s.dt_max = resume.dt_max;
    s.dt_min_hits = resume.dt_min_hits;
    s.excluded_density = resume.excluded_density;
    s.excluded_position = resume.excluded_position;
    s.diagnostics = resume.diagnostics;
    s.restarts = resume.restarts + 1;
    s.restart_time = resume.time;
    backend_->upload(particles_to_resume(resume, initial_));
  } else {
    backend_->upload(initial_);
  }
  log.line("shoal " + std::string(shoal_version()) + ": " + spec_.file + " (" + std::to_string(s.particles_initial) +
           " particles, " + std::to_string(s.fluid_initial) + " fluid)");
  log.line("backend: " + backend_->name());
  s.earlier_run = opt.earlier_run;
  if (!opt.earlier_run.empty())
    log.line("the earlier run in " + opt.out_dir + " ended " + opt.earlier_run +
             (opt.restart ? "; going on from its checkpoint" : "; replaced (--force)"));
  if (opt.restart) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "restart %d from %s: t = %.6f s, step %ld, %zu particles", s.restarts,
                  ck_path.c_str(), resume.time, resume.step, backend_->size());
    log.line(buf);
  }

  long last_written = opt.restart ? resume.step : -1;  // a checkpoint is always beside a frame of its step
  const double resume_time = opt.restart ? resume.time : -1;
  GaugeRecorder gauges(spec_.gauges, c, files ? opt.out_dir : "", resume_time, resume.gauge_next);
  std::vector<double> gauge_sums;
  std::vector<Vec3d> body_disp(spec_.motions.size()), body_vel(spec_.motions.size());
  const auto move_bodies = [&](double t) {
    if (spec_.motions.empty()) return;
    for (std::size_t b = 0; b < spec_.motions.size(); ++b) {
      const BodyState st = evaluate_motion(spec_.motions[b], t);
      body_disp[b] = st.displacement;
      body_vel[b] = st.velocity;
    }
    backend_->move_bodies(body_disp, body_vel);
  };
  const auto sample_gauges = [&](double t) {
    if (!gauges.due(t)) return;
    backend_->gauge_sums(gauges.probes(), gauges.context(), gauge_sums);
    gauges.record(t, gauge_sums);
  };
  for (const auto& m : spec_.motions)
    for (const auto& w : motion_warnings(m)) log.line(w);

  DiagnosticsRecorder diagnostics(spec_, setup_, files ? opt.out_dir : "", resume_time, resume.diagnostics);
  if (opt.restart) writer->resume(resume.frames);
  const auto record_diagnostics = [&](double t, long step) {
    diagnostics.record(t, step, current_, s.excluded_density, s.excluded_position);
    s.diagnostics = diagnostics.summary();
  };
  const auto start = clock::now();
  const double wall_before = opt.restart ? resume.wall_s : 0;
  const auto wall_now = [&] { return wall_before + std::chrono::duration<double>(clock::now() - start).count(); };
  double t = opt.restart ? resume.time : 0;
  long step = opt.restart ? resume.step : 0;
  const double t_begin = t;
  const long step_begin = step;
  // The next output time; a restart with another TimeOut counts from the restart time.
  double next_out = rs.time_out;
  if (opt.restart)
    next_out = resume.time_out == rs.time_out ? resume.next_out : t + rs.time_out;
  double dt_next = f.dt_fixed > 0 ? f.dt_fixed : (opt.restart && resume.dt_next > 0 ? resume.dt_next : f.dt_ini);
  // Verlet: the backend keeps no state before the checkpoint, so a restart begins with an Euler step (as
  // every VerletSteps-th step is); Symplectic goes on as if never stopped.
  int verlet_counter = opt.restart ? std::max(f.verlet_steps - 1, 0) : 0;

  const auto save_checkpoint = [&] {
    Checkpoint ck;
    ck.time = t; ck.step = step; ck.next_out = next_out; ck.time_out = rs.time_out;
    ck.gauge_next = gauges.next_time(); ck.dt_next = dt_next;
    ck.wall_s = wall_now(); ck.dt_min = std::isfinite(s.dt_min) ? s.dt_min : 0; ck.dt_max = s.dt_max;
    ck.dt_min_hits = s.dt_min_hits;
    ck.particles_initial = s.particles_initial; ck.fluid_initial = s.fluid_initial;
    ck.excluded_density = s.excluded_density; ck.excluded_position = s.excluded_position;
    ck.restarts = s.restarts;
    ck.diagnostics = s.diagnostics;
    ck.frames = writer->frame_list();
    ck.excluded = excluded_;
    ck.params = physics_parameters(spec_.params);
    write_checkpoint(ck_path, ck, current_);
  };
  const auto write_outputs = [&](double t, long step) {
    if (!files && !opt.output_without_files) return;
    last_written = step;
    backend_->download(current_);
    record_diagnostics(t, step);
    if (opt.on_output) opt.on_output(t, step, current_);
    if (!files) return;
    writer->write(current_, c, t, step);
    s.outputs = writer->frames();
    s.steps = step;
    s.time = t;
    s.wall_s = wall_now();
    write_excluded_csv(opt.out_dir + "/excluded.csv", excluded_);
    write_run_json(opt.out_dir + "/run.json", *this, s);
    save_checkpoint();
  };
  const auto choose_dt = [&](double dt_cfl) {
    if (f.dt_fixed > 0) return f.dt_fixed;
    if (!std::isfinite(dt_cfl)) throw PhysicsError("the time step is not finite (NaN velocity or acceleration)");
    if (dt_cfl < f.dt_min) { ++s.dt_min_hits; return f.dt_min; }
    return dt_cfl;
  };

  auto last_progress = start;
  bool output_failed = false;
  move_bodies(t);
  try {
    if (!opt.restart) {
      write_outputs(0, 0);
      sample_gauges(0);
    } else {
      s.outputs = writer->frames();
    }
    while (t < rs.time_max * (1 - 1e-12)) {
      if (opt.max_steps >= 0 && step >= opt.max_steps) break;
      if (opt.stop && *opt.stop) { s.status = "interrupted"; s.exit_code = 3; s.message = "interrupted by signal"; break; }
      double dt;
      if (f.step == StepAlgorithm::Symplectic) {
        dt = dt_next;
        backend_->begin_step(dt);
        const StepMaxima pre = backend_->interact();
        backend_->symplectic_predictor(dt);
        const StepMaxima cor = backend_->interact();
        backend_->symplectic_corrector(dt);
        dt_next = choose_dt(std::min(cfl_time_step(pre, c.h, c.c0, f.cfl), cfl_time_step(cor, c.h, c.c0, f.cfl)));
      } else {
        dt = choose_dt(cfl_time_step(backend_->interact(), c.h, c.c0, f.cfl));
        const bool euler = ++verlet_counter >= f.verlet_steps;
        if (euler) verlet_counter = 0;
        backend_->verlet_step(dt, euler);
      }
      backend_->apply_damping(dt);
      t += dt;
      ++step;
      s.dt_min = std::min(s.dt_min, dt);
      s.dt_max = std::max(s.dt_max, dt);
      const std::size_t before = excluded_.size();
      const InvalidParticle bad = backend_->exclude_invalid(t, step, excluded_);
      for (std::size_t i = before; i < excluded_.size(); ++i) {
        const auto& e = excluded_[i];
        (e.reason == ExclusionReason::Density ? s.excluded_density : s.excluded_position)++;
        char buf[200];
        std::snprintf(buf, sizeof buf, "excluded particle %u (%s) at step %ld, t = %.6f s, x = (%.4f, %.4f, %.4f), rho = %.2f",
                      e.id, name_of(e.reason), step, t, e.pos.x, e.pos.y, e.pos.z, double(e.rho));
        if (tty && !opt.quiet) std::fputs("\n", stderr);
        log.line(buf);
      }
      if (bad.found) {
        char buf[240];
        std::snprintf(buf, sizeof buf, "particle %u has a non-finite state at step %ld, t = %.6f s: x = (%g, %g, %g), u = (%g, %g, %g), rho = %g",
                      bad.id, step, t, bad.pos.x, bad.pos.y, bad.pos.z, double(bad.vel.x), double(bad.vel.y),
                      double(bad.vel.z), double(bad.rho));
        backend_->rewind_last_step();
        t -= dt;
        --step;
        throw PhysicsError(buf);
      }
      if (backend_->size() == initial_.size() - s.fluid_initial)
        throw PhysicsError("every fluid particle has been excluded");
      sample_gauges(t);
      move_bodies(t);
      if (t >= next_out * (1 - 1e-12)) {
        while (next_out <= t * (1 + 1e-12)) next_out += rs.time_out;
        write_outputs(t, step);
      }
      const auto now = clock::now();
      // A line after the first step (a slow 3D run shows its rate and ETA at once), then every progress_every_s.
      if (step == step_begin + 1 || std::chrono::duration<double>(now - last_progress).count() >= opt.progress_every_s) {
        last_progress = now;
        const double wall = std::chrono::duration<double>(now - start).count();  // since this start or restart
        const double eta = t > t_begin ? wall * (rs.time_max - t) / (t - t_begin) : 0;
        const double rate = wall > 0 ? (step - step_begin) / wall : 0;
        char buf[200];
        std::snprintf(buf, sizeof buf, "t = %.4f / %.4f s   step %ld   %.*f steps/s   %zu particles   dt %.2e s   ETA %s",
                      t, rs.time_max, step, rate < 10 ? 1 : 0, rate, backend_->size(), dt, format_duration(eta).c_str());
        log.progress(buf, tty);
      }
    }
    if (s.status == "running") { s.status = "finished"; s.exit_code = 0; }
  } catch (const PhysicsError& e) {
    s.status = "failed";
    s.exit_code = 1;
    s.message = e.what();
    if (tty && !opt.quiet) std::fputs("\n", stderr);
    log.line(std::string("error: ") + e.what());
  } catch (const OutputError& e) {
    // Disk full or a file-size limit: the last complete frame and checkpoint stay as they were; nothing more is
    // written but an attempt at run.json that says so.
    s.status = "failed";
    s.exit_code = 1;
    s.message = std::string("output failed: ") + e.what();
    output_failed = true;
    if (tty && !opt.quiet) std::fputs("\n", stderr);
    log.line("error: " + s.message);
  }
  s.steps = step;
  s.time = t;
  s.wall_s = wall_now();
  backend_->download(current_);
  s.particles_final = current_.size();
  s.fluid_final = current_.count(kFluid);
  if (!std::isfinite(s.dt_min)) s.dt_min = 0;
  if (output_failed) {
    try { write_run_json(opt.out_dir + "/run.json", *this, s); } catch (const std::exception&) {}
  } else if ((files || opt.output_without_files) && last_written != step) {
    record_diagnostics(t, step);
  }
  if (files && !output_failed) {
    if (s.status != "failed" && last_written != step) writer->write(current_, c, t, step);
    if (s.status == "failed" && last_written != step) {
      writer->write(current_, c, t, step);
      log.line("the state before the failing step is the last output step; excluded.csv and run.json say what happened");
    }
    s.outputs = writer->frames();
    write_excluded_csv(opt.out_dir + "/excluded.csv", excluded_);
    write_run_json(opt.out_dir + "/run.json", *this, s);
    // A failed run keeps the checkpoint of its last good output step (restarting at the failure would fail again).
    if (s.status != "failed") save_checkpoint();
  }
  if (tty && !opt.quiet) std::fputs("\n", stderr);
  char buf[200];
  std::snprintf(buf, sizeof buf, "%s: %ld steps, t = %.4f s, %.1f s wall, %.3g particle-steps/s, %zu excluded",
                s.status.c_str(), step, t, s.wall_s, s.particle_steps_per_s(), excluded_.size());
  log.line(buf);
  log.keep_progress(buf);
  return s;
}

}  // namespace shoal
