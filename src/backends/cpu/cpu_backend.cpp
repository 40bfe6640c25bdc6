// CPU (OpenMP) backend: particle arrays in cell order, the dispatcher from the formulation to one
// compiled force loop, and the integration stages.
#include <omp.h>

#ifndef SHOAL_CELL_DIVISOR
#define SHOAL_CELL_DIVISOR 2
#endif

#include <chrono>
#include <functional>
#include <cmath>
#include <cstdlib>
#include <stdexcept>

#include "backends/common/term_selection.hpp"
#include "backends/common/stage_setup.hpp"
#include "backends/cpu/forces.hpp"
#include "backends/cpu/free_surface_pass.hpp"
#include "shoal/physics/eos.hpp"
#include "measure/gauges.hpp"
#include "solver/backend.hpp"

namespace shoal {

namespace {

using ForcesFn = StepMaxima (*)(const void* terms, const CellList&, const InteractionInput&, const InteractionOutput&);

template <class Terms>
StepMaxima forces_entry(const void* terms, const CellList& cells, const InteractionInput& in,
                        const InteractionOutput& out) {
  return compute_forces(*static_cast<const Terms*>(terms), cells, in, out);
}

// Owns the ForceTerms object of the selected combination and the matching loop.
struct ForceKernel {
  std::shared_ptr<void> terms;
  ForcesFn fn = nullptr;
  std::string description;
  bool shifting = false;
  bool cleaning = false;
  bool ale = false, ncpress = false;
};

ForceKernel select_forces(const SimulationSetup& s) {
  return with_force_terms(s, [&](const auto& terms) {
    using Terms = std::decay_t<decltype(terms)>;
    return ForceKernel{std::make_shared<Terms>(terms), &forces_entry<Terms>, describe(s, terms),
                       Terms::ShiftingType::active, Terms::CleaningType::active, Terms::AleType::active,
                       Terms::PressureType::active};
  });
}

template <class T>
void permute(std::vector<T>& v, const std::vector<std::uint32_t>& order, std::vector<T>& scratch) {
  scratch.resize(v.size());
  const long n = long(order.size());
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i) scratch[i] = v[order[i]];
  v.swap(scratch);
}

class CpuBackend final : public Backend {
 public:
  static constexpr int kCellDivisor = SHOAL_CELL_DIVISOR;
  CpuBackend(const SimulationSetup& s, const Vec3d& grid_min, const Vec3d& grid_max, const Vec3d& domain_min,
             const Vec3d& domain_max)
      : setup_(s), eos_(s.constants.rho0, s.constants.gamma, s.constants.c0, s.constants.background_pressure), forces_(select_forces(s)) {
    if (s.run.threads > 0) omp_set_num_threads(s.run.threads);
    cells_.configure(grid_min, grid_max, s.constants.support(), s.constants.dim, kCellDivisor, s.constants.periodic);
    shift_law_ = make_shift_law(s);
    advanced_ = s.formulation.advanced_shifting();
    if (advanced_) {
      adv_law_ = make_advanced_shift_law(s);
      surface_params_ = make_surface_params(s);
      // The kernel of the pass is the run's, chosen here once.
      if (s.formulation.kernel == KernelKind::Wendland) surface_pass_ = surface_pass(WendlandC2(s.constants.h, s.constants.dim));
      else surface_pass_ = surface_pass(CubicSpline(s.constants.h, s.constants.dim));
    }
    limits_ = make_limits(s, domain_min, domain_max);
  }

  std::string name() const override {
    const char* policy = std::getenv("OMP_WAIT_POLICY");
    const std::string wait = !policy ? "default wait policy"
                             : std::getenv("SHOAL_WAIT_POLICY_SET") ? "passive wait, set by shoal"
                                                                   : std::string("OMP_WAIT_POLICY=") + policy;
    return "cpu (OpenMP, " + std::to_string(omp_get_max_threads()) + " threads, " + wait + "): " + forces_.description;
  }

  void upload(const Particles& p) override {
    pos_ = p.pos; vel_ = p.vel; rho_ = p.rho; type_ = p.type; id_ = p.id;
    has_bodies_ = false;
    for (auto b : p.body) has_bodies_ = has_bodies_ || b != 0;
    if (has_bodies_) { body_ = p.body; origin_ = p.pos; }
    else { body_.clear(); origin_.clear(); }
    pos_prev_ = pos_; vel_prev_ = vel_; rho_prev_ = rho_;
    ace_.assign(size(), Vec3f());
    drho_.assign(size(), 0);
    press_.assign(size(), 0);
    inv_rho_.assign(size(), 0);
    if (forces_.shifting) shift_.assign(size(), ShiftAccum{});  // allocated only when shifting is on
    if (forces_.cleaning) {  // only with divergence cleaning: psi starts at 0, or where a checkpoint left it
      psi_ = p.psi.size() == size() ? p.psi : std::vector<real>(size(), 0);
      dpsi_.assign(size(), 0);
    }
  }
  void download(Particles& p) const override {
    p.pos = pos_; p.vel = vel_; p.rho = rho_; p.type = type_; p.id = id_;
    if (has_bodies_) p.body = body_;
    else p.body.assign(size(), 0);
    if (forces_.cleaning) p.psi = psi_;
    else p.psi.clear();
    p.surface_type.clear();
    p.surface_normal.clear();
    if (advanced_ && setup_.run.save_free_surface) {
      const bool known = surface_.size() == size();  // before the first step nothing is classified yet
      p.surface_type.resize(size(), kIsolated);
      p.surface_normal.resize(size());
      for (std::size_t i = 0; known && i < size(); ++i) {
        p.surface_type[i] = surface_[i].type;
        p.surface_normal[i] = surface_[i].normal;
      }
    }
  }
  std::size_t size() const override { return pos_.size(); }
  void gauge_sums(const std::vector<GaugeProbe>& probes, const ProbeContext& c, std::vector<double>& sums) override {
    accumulate_probes(probes, c, pos_.data(), vel_.data(), rho_.data(), type_.data(), size(), sums);
  }
  std::size_t memory_bytes() const override {
    const std::size_t per = sizeof(Vec3d) * 2 + sizeof(Vec3f) * 5 + sizeof(real) * 6 + 1 + 4 * 3;
    return per * size() + cells_.cell_begin().size() * 4 + shift_.capacity() * sizeof(ShiftAccum) +
           surface_.capacity() * sizeof(SurfaceState) + adv_shift_.capacity() * sizeof(Vec3f) +
           (psi_.capacity() + psi0_.capacity() + dpsi_.capacity()) * sizeof(real);
  }

  void begin_step(double dt) override { step_dt_ = dt; }

  StepMaxima interact() override {
    sort_by_cell();
    return forces_only(advanced_ && !predicted_);
  }

  // EOS and the force loop on the sorted state; surface_pass: advanced shifting's pass first (at t^n).
  StepMaxima forces_only(bool surface_pass = false) {
    const long n = long(size());
#pragma omp parallel for schedule(static)
    for (long i = 0; i < n; ++i) {
      press_[i] = eos_.pressure(rho_[i]);
      inv_rho_[i] = real(1) / rho_[i];
    }
    InteractionInput in{std::uint32_t(n), pos_.data(), vel_.data(), rho_.data(), press_.data(), inv_rho_.data(), type_.data(),
                        forces_.cleaning ? psi_.data() : nullptr};
    if (advanced_) {
      if (surface_pass || adv_shift_.size() != size()) advanced_shift_pass(in);  // (the latter: a benchmark's)
      if (forces_.ale) {
        in.shift_disp = adv_shift_.data();
        in.inv_dt = step_dt_ > 0 ? real(1 / step_dt_) : real(0);
      }
      if (forces_.ncpress) in.surface = surface_.data();
    }
    InteractionOutput out{ace_.data(), drho_.data(), forces_.shifting ? shift_.data() : nullptr,
                          forces_.cleaning ? dpsi_.data() : nullptr};
    return forces_.fn(forces_.terms.get(), cells_, in, out);
  }

  void symplectic_predictor(double dt) override {
    pos0_ = pos_; vel0_ = vel_; rho0_ = rho_;
    const stage::Params p = params(dt);
    const long n = long(size());
#pragma omp parallel for schedule(static)
    for (long i = 0; i < n; ++i) stage::predictor(type_[i], pos_[i], vel_[i], rho_[i], ace_[i], drho_[i], p);
    if (forces_.cleaning) {
      psi0_ = psi_;
#pragma omp parallel for schedule(static)
      for (long i = 0; i < n; ++i) stage::psi_predictor(type_[i], psi_[i], dpsi_[i], p.dt);
    }
    predicted_ = true;
  }

  void symplectic_corrector(double dt) override {
    if (!predicted_) throw std::logic_error("corrector without predictor");
    const stage::Params p = params(dt);
    const bool shifting = forces_.shifting;
    const long n = long(size());
#pragma omp parallel for schedule(static)
    for (long i = 0; i < n; ++i)
      stage::corrector(type_[i], pos0_[i], vel0_[i], rho0_[i], pos_[i], vel_[i], rho_[i], ace_[i], drho_[i],
                       shifting ? &shift_[i] : nullptr, shift_law_, advanced_ ? &adv_shift_[i] : nullptr, p);
    if (forces_.cleaning) {
#pragma omp parallel for schedule(static)
      for (long i = 0; i < n; ++i) stage::psi_corrector(type_[i], psi0_[i], psi_[i], dpsi_[i], p.dt);
    }
    predicted_ = false;
  }

  void verlet_step(double dt, bool euler) override {
    const stage::Params p = params(dt);
    const bool shifting = forces_.shifting;
    const long n = long(size());
#pragma omp parallel for schedule(static)
    for (long i = 0; i < n; ++i)
      stage::verlet(type_[i], pos_[i], vel_[i], rho_[i], pos_prev_[i], vel_prev_[i], rho_prev_[i], ace_[i], drho_[i],
                    shifting ? &shift_[i] : nullptr, shift_law_, p, euler);
  }

  InvalidParticle exclude_invalid(double time, long step, std::vector<ExcludedParticle>& excluded) override {
    const std::size_t n = size();
    const long ln = long(n);
    long first_bad = ln, flagged = 0;
    // Parallel scan (the common case: nothing to do), then a serial pass only when something was found.
#pragma omp parallel for schedule(static) reduction(min : first_bad) reduction(+ : flagged)
    for (long i = 0; i < ln; ++i) {
      if (!stage::finite_state(pos_[i], vel_[i], rho_[i])) first_bad = std::min(first_bad, i);
      else if (type_[i] == kFluid && limits_.outside(pos_[i], rho_[i])) ++flagged;
    }
    if (first_bad < ln) return {true, id_[first_bad], pos_[first_bad], vel_[first_bad], rho_[first_bad]};
    if (flagged == 0) return {};
    std::size_t removed = 0;
    for (std::size_t i = 0; i < n; ++i) {
      if (type_[i] != kFluid || !limits_.outside(pos_[i], rho_[i])) continue;
      excluded.push_back({id_[i], pos_[i], vel_[i], rho_[i],
                          limits_.density_out(rho_[i]) ? ExclusionReason::Density : ExclusionReason::Position, time, step});
      type_[i] = kExcludedMark;
      ++removed;
    }
    if (removed) compact();
    return {};
  }

  void move_bodies(const std::vector<Vec3d>& displacement, const std::vector<Vec3d>& velocity) override {
    if (!has_bodies_) return;
    const long n = long(size());
#pragma omp parallel for schedule(static)
    for (long i = 0; i < n; ++i) {
      const int b = body_[i];
      if (b == 0) continue;
      pos_[i] = origin_[i] + displacement[b - 1];
      vel_[i] = Vec3f(velocity[b - 1]);
    }
  }

  void apply_damping(double dt) override {
    if (setup_.damping.empty()) return;
    const long n = long(size());
#pragma omp parallel for schedule(static)
    for (long i = 0; i < n; ++i) {
      if (type_[i] != kFluid) continue;
      for (const auto& zone : setup_.damping) vel_[i] = zone.damp(pos_[i], vel_[i], dt);
    }
  }

  void rewind_last_step() override {
    if (setup_.formulation.step == StepAlgorithm::Verlet) {
      pos_ = pos_prev_; vel_ = vel_prev_; rho_ = rho_prev_;
    } else if (!pos0_.empty()) {
      pos_ = pos0_; vel_ = vel0_; rho_ = rho0_;
      if (forces_.cleaning) psi_ = psi0_;
    }
  }

  InteractionTimes time_interaction(int repeats) override {
    using clock = std::chrono::steady_clock;
    double sort_s = 0, force_s = 0;
    for (int r = 0; r < repeats; ++r) {
      const auto t0 = clock::now();
      sort_by_cell();
      const auto t1 = clock::now();
      forces_only();
      const auto t2 = clock::now();
      sort_s += std::chrono::duration<double>(t1 - t0).count();
      force_s += std::chrono::duration<double>(t2 - t1).count();
    }
    return {sort_s / repeats, force_s / repeats};
  }

 private:
  static constexpr std::uint8_t kExcludedMark = 255;

  stage::Params params(double dt) const { return make_stage_params(setup_, dt); }

  template <class Kernel>
  std::function<void(const InteractionInput&)> surface_pass(const Kernel& w) {
    return [this, w](const InteractionInput& in) {
      detect_free_surface(w, surface_params_, cells_, in, surface_, surface_scratch_);
    };
  }

  // Advanced shifting: the free-surface pass on the state at t^n (sorted, with its 1/rho) and the
  // displacement the corrector will add.
  void advanced_shift_pass(const InteractionInput& in) {
    surface_pass_(in);
    adv_shift_.resize(size());
    const long n = long(size());
#pragma omp parallel for schedule(static)
    for (long i = 0; i < n; ++i) adv_shift_[i] = type_[i] == kFluid ? adv_law_.displacement(surface_[i]) : Vec3f();
  }

  void sort_by_cell() {
    cells_.build(pos_, order_);
    permute(pos_, order_, scratch_d3_);
    permute(vel_, order_, scratch_f3_);
    permute(rho_, order_, scratch_f_);
    permute(type_, order_, scratch_u8_);
    permute(id_, order_, scratch_u32_);
    if (forces_.cleaning) permute(psi_, order_, scratch_f_);
    if (has_bodies_) {
      permute(body_, order_, scratch_u8_);
      permute(origin_, order_, scratch_d3_);
    }
    if (setup_.formulation.step == StepAlgorithm::Verlet) {
      permute(pos_prev_, order_, scratch_d3_);
      permute(vel_prev_, order_, scratch_f3_);
      permute(rho_prev_, order_, scratch_f_);
    } else if (predicted_) {
      permute(pos0_, order_, scratch_d3_);
      permute(vel0_, order_, scratch_f3_);
      permute(rho0_, order_, scratch_f_);
      if (forces_.cleaning) permute(psi0_, order_, scratch_f_);
      if (advanced_) {
        permute(adv_shift_, order_, scratch_f3_);
        permute(surface_, order_, scratch_surface_);
      }
    }
  }

  void compact() {
    std::size_t j = 0;
    for (std::size_t i = 0; i < size(); ++i) {
      if (type_[i] == kExcludedMark) continue;
      pos_[j] = pos_[i]; vel_[j] = vel_[i]; rho_[j] = rho_[i]; type_[j] = type_[i]; id_[j] = id_[i];
      pos_prev_[j] = pos_prev_[i]; vel_prev_[j] = vel_prev_[i]; rho_prev_[j] = rho_prev_[i];
      if (has_bodies_) { body_[j] = body_[i]; origin_[j] = origin_[i]; }
      if (forces_.cleaning) psi_[j] = psi_[i];
      ++j;
    }
    if (has_bodies_) { body_.resize(j); origin_.resize(j); }
    pos_.resize(j); pos_prev_.resize(j); vel_.resize(j); rho_.resize(j); type_.resize(j); id_.resize(j); vel_prev_.resize(j); rho_prev_.resize(j);
    ace_.resize(j); drho_.resize(j); press_.resize(j); inv_rho_.resize(j);
    if (forces_.shifting) shift_.resize(j);
    if (forces_.cleaning) { psi_.resize(j); dpsi_.resize(j); }
  }

  SimulationSetup setup_;
  TaitEos eos_;
  ForceKernel forces_;
  CellList cells_;
  std::vector<Vec3d> pos_, pos0_, pos_prev_, origin_, scratch_d3_;
  std::vector<Vec3f> vel_, vel0_, vel_prev_, ace_, scratch_f3_;
  std::vector<real> rho_, rho0_, rho_prev_, drho_, press_, inv_rho_, scratch_f_;
  std::vector<std::uint8_t> type_, body_, scratch_u8_;
  std::vector<std::uint32_t> id_, order_, scratch_u32_;
  bool predicted_ = false;
  bool has_bodies_ = false;
  double step_dt_ = 0;  // the Symplectic step being taken (begin_step)
  std::vector<ShiftAccum> shift_;
  std::vector<real> psi_, psi0_, dpsi_;  // divergence cleaning only
  ShiftLaw shift_law_;
  stage::Limits limits_;
  bool advanced_ = false;  // advanced shifting: the arrays below exist only then
  AdvancedShiftLaw adv_law_;
  SurfaceParams surface_params_;
  std::function<void(const InteractionInput&)> surface_pass_;
  SurfaceScratch surface_scratch_;
  std::vector<SurfaceState> surface_, scratch_surface_;
  std::vector<Vec3f> adv_shift_;
};

}  // namespace

const char* name_of(ExclusionReason r) { return r == ExclusionReason::Density ? "density" : "position"; }

std::unique_ptr<Backend> make_cpu_backend(const SimulationSetup& setup, const Vec3d& grid_min, const Vec3d& grid_max,
                                          const Vec3d& domain_min, const Vec3d& domain_max) {
  return std::make_unique<CpuBackend>(setup, grid_min, grid_max, domain_min, domain_max);
}

}  // namespace shoal
